#pragma once
// A minimal streaming JSON writer: objects, arrays, strings, numbers, null.
// Non-finite numbers and empty optionals are written as null (JSON has no NaN).
#include <cstdint>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace ssm::tools {

class JsonWriter {
 public:
  JsonWriter& begin_object();
  JsonWriter& end_object();
  JsonWriter& begin_array();
  JsonWriter& end_array();
  JsonWriter& key(std::string_view k);
  JsonWriter& value(std::string_view s);
  JsonWriter& value(const char* s) { return value(std::string_view(s)); }
  JsonWriter& value(double d);
  JsonWriter& value(std::int64_t i);
  JsonWriter& value(int i) { return value(static_cast<std::int64_t>(i)); }
  JsonWriter& value(bool b);
  JsonWriter& value(std::optional<double> d) { return d ? value(*d) : null(); }
  JsonWriter& null();
  std::string str() const { return out_.str(); }

 private:
  void separate();
  JsonWriter& close(char bracket);
  std::ostringstream out_;
  std::vector<bool> first_;   // per open container: nothing written yet
  bool after_key_ = false;
};

std::string json_escape(std::string_view s);

}  // namespace ssm::tools
