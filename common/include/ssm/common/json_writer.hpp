#pragma once
// A minimal streaming JSON writer: objects, arrays, strings, numbers, null.
// Non-finite numbers and empty optionals are written as null (JSON has no NaN).
// Two layouts: kIndented (one member per line, two spaces per level: the trial
// report) and kInline (", " between members, all on one line unless
// line_break() asks for a new one: e2e_latency's compact summary).
#include <cstdint>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace ssm::common {

class JsonWriter {
 public:
  enum class Layout { kIndented, kInline };
  explicit JsonWriter(Layout layout = Layout::kIndented) : layout_(layout) {}

  JsonWriter& begin_object();
  JsonWriter& end_object();
  JsonWriter& begin_array();
  JsonWriter& end_array();
  JsonWriter& key(std::string_view k);
  JsonWriter& value(std::string_view s);
  JsonWriter& value(const char* s) { return value(std::string_view(s)); }
  JsonWriter& value(double d);   // %.6g
  JsonWriter& value(std::int64_t i);
  JsonWriter& value(std::uint64_t i);
  JsonWriter& value(int i) { return value(static_cast<std::int64_t>(i)); }
  JsonWriter& value(bool b);
  JsonWriter& value(std::optional<double> d) { return d ? value(*d) : null(); }
  // A number with exactly `decimals` digits after the point (%.Nf).
  JsonWriter& fixed(double d, int decimals);
  JsonWriter& null();
  // kInline: the next member or element starts a new line, indented one space
  // per open container (so it lines up under the opening bracket). kIndented: no effect.
  JsonWriter& line_break();
  std::string str() const { return out_.str(); }

 private:
  void separate();
  JsonWriter& close(char bracket);
  Layout layout_;
  std::ostringstream out_;
  std::vector<bool> first_;   // per open container: nothing written yet
  bool after_key_ = false;
  bool line_break_ = false;
};

// s as a quoted JSON string: ", \ and control characters escaped.
std::string json_escape(std::string_view s);

}  // namespace ssm::common
