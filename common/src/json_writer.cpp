#include "ssm/common/json_writer.hpp"

#include <cmath>
#include <cstdio>

#include "ssm/logger/lcm_json.hpp"

namespace ssm::common {

std::string json_escape(std::string_view s) {
  // One escaper for the project: core's, which also keeps the output valid
  // UTF-8 (a stray byte becomes its Latin-1 code point).
  std::string o;
  logger::lcm_json::append_string(o, s);
  return o;
}

void JsonWriter::separate() {
  if (after_key_) {
    after_key_ = false;
    return;
  }
  if (!first_.empty()) {
    const bool first = first_.back();
    if (!first) out_ << ",";
    if (layout_ == Layout::kIndented) {
      out_ << "\n" << std::string(2 * first_.size(), ' ');
    } else if (line_break_) {
      out_ << "\n" << std::string(first_.size(), ' ');
    } else if (!first) {
      out_ << " ";
    }
    first_.back() = false;
  }
  line_break_ = false;
}

JsonWriter& JsonWriter::line_break() {
  line_break_ = layout_ == Layout::kInline;
  return *this;
}

JsonWriter& JsonWriter::begin_object() {
  separate();
  out_ << "{";
  first_.push_back(true);
  return *this;
}
JsonWriter& JsonWriter::close(char bracket) {
  const bool empty = first_.back();
  first_.pop_back();
  if (!empty && layout_ == Layout::kIndented) out_ << "\n" << std::string(2 * first_.size(), ' ');
  out_ << bracket;
  return *this;
}
JsonWriter& JsonWriter::end_object() { return close('}'); }
JsonWriter& JsonWriter::begin_array() {
  separate();
  out_ << "[";
  first_.push_back(true);
  return *this;
}
JsonWriter& JsonWriter::end_array() { return close(']'); }
JsonWriter& JsonWriter::key(std::string_view k) {
  separate();
  out_ << json_escape(k) << ": ";
  after_key_ = true;
  return *this;
}
JsonWriter& JsonWriter::value(std::string_view s) {
  separate();
  out_ << json_escape(s);
  return *this;
}
JsonWriter& JsonWriter::value(double d) {
  separate();
  if (!std::isfinite(d)) {
    out_ << "null";
  } else {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", d);
    out_ << buf;
  }
  return *this;
}
JsonWriter& JsonWriter::fixed(double d, int decimals) {
  separate();
  if (!std::isfinite(d)) {
    out_ << "null";
  } else {
    char buf[352];   // %.Nf of the largest double with N <= 17
    std::snprintf(buf, sizeof buf, "%.*f", decimals < 0 ? 0 : (decimals > 17 ? 17 : decimals), d);
    out_ << buf;
  }
  return *this;
}
JsonWriter& JsonWriter::value(std::int64_t i) {
  separate();
  out_ << i;
  return *this;
}
JsonWriter& JsonWriter::value(std::uint64_t i) {
  separate();
  out_ << i;
  return *this;
}
JsonWriter& JsonWriter::value(bool b) {
  separate();
  out_ << (b ? "true" : "false");
  return *this;
}
JsonWriter& JsonWriter::null() {
  separate();
  out_ << "null";
  return *this;
}

}  // namespace ssm::common
