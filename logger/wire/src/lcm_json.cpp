#include "ssm/logger/lcm_json.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <vector>

namespace ssm::logger::lcm_json {

using lcm_schema::Member;
using lcm_schema::Primitive;
using lcm_schema::Registry;
using lcm_schema::Struct;

std::optional<uint64_t> read_fingerprint(const uint8_t* data, std::size_t size) {
  if (size < 8) return std::nullopt;
  uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v = (v << 8) | data[i];
  return v;
}

std::string fingerprint_hex(uint64_t fingerprint) {
  char buf[19] = "0x";
  static constexpr char kHex[] = "0123456789abcdef";
  for (int i = 0; i < 16; ++i) buf[2 + i] = kHex[(fingerprint >> (60 - 4 * i)) & 0xf];
  return std::string(buf, 18);
}

namespace {

// Length of the valid UTF-8 sequence starting at s[i], or 0 if invalid.
std::size_t utf8_length(std::string_view s, std::size_t i) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = b(i);
  std::size_t n = 0;
  uint32_t cp = 0;
  if (c >= 0xc2 && c <= 0xdf) { n = 2; cp = c & 0x1f; }
  else if (c >= 0xe0 && c <= 0xef) { n = 3; cp = c & 0x0f; }
  else if (c >= 0xf0 && c <= 0xf4) { n = 4; cp = c & 0x07; }
  else return 0;
  if (i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    if ((b(i + k) & 0xc0) != 0x80) return 0;
    cp = (cp << 6) | (b(i + k) & 0x3f);
  }
  if ((n == 3 && (cp < 0x800 || (cp >= 0xd800 && cp <= 0xdfff))) || (n == 4 && (cp < 0x10000 || cp > 0x10ffff)))
    return 0;
  return n;
}

void append_u00(std::string& out, unsigned char c) {
  static constexpr char kHex[] = "0123456789abcdef";
  out += "\\u00";
  out += kHex[c >> 4];
  out += kHex[c & 0xf];
}

template <typename T>
void append_number(std::string& out, T v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

template <typename F>
void append_floating(std::string& out, F v) {
  if (std::isnan(v)) { out += "\"nan\""; return; }
  if (std::isinf(v)) { out += v > 0 ? "\"inf\"" : "\"-inf\""; return; }
  append_number(out, v);
}

class Decoder {
 public:
  Decoder(const Registry& reg, const uint8_t* data, std::size_t size) : reg_(reg), data_(data), size_(size) {}

  void skip_fingerprint(const Struct& s) {
    const uint64_t want = reg_.fingerprint(s.full_name());
    const auto got = read_fingerprint(data_, size_);
    if (!got) throw DecodeError("payload of " + std::to_string(size_) + " bytes has no fingerprint", 0);
    if (*got != want)
      throw DecodeError("fingerprint " + fingerprint_hex(*got) + " is not " + s.full_name() + "'s " +
                            fingerprint_hex(want), 0);
    pos_ = 8;
  }

  void decode_struct(const Struct& s, std::string& out, int depth) {
    if (depth > 64) fail("types nested more than 64 deep");
    // Values of the scalar integer members, for variable dimensions.
    std::vector<std::pair<const std::string*, int64_t>> ints;
    out += '{';
    bool first = true;
    for (const Member& m : s.members) {
      if (!first) out += ',';
      first = false;
      append_string(out, m.name);
      out += ':';
      std::vector<int64_t> counts;
      for (const auto& d : m.dims) {
        int64_t n = d.fixed;
        if (d.variable) {
          n = 0;
          for (const auto& [name, v] : ints)
            if (*name == d.size) n = v;
          if (n < 0) fail(s.full_name() + "." + m.name + ": negative size " + d.size + "=" + std::to_string(n));
        }
        counts.push_back(n);
      }
      if (counts.empty()) {
        const int64_t v = decode_value(m, out, depth);
        if (m.primitive && *m.primitive != Primitive::kString && *m.primitive != Primitive::kFloat &&
            *m.primitive != Primitive::kDouble)
          ints.emplace_back(&m.name, v);
      } else {
        decode_array(m, counts, 0, out, depth);
      }
    }
    out += '}';
  }

  std::size_t pos() const { return pos_; }

 private:
  [[noreturn]] void fail(const std::string& what) const { throw DecodeError(what, pos_); }

  const uint8_t* take(std::size_t n, const char* what) {
    if (size_ - pos_ < n)
      fail(std::string("payload ends inside ") + what + " (need " + std::to_string(n) + " bytes, " +
           std::to_string(size_ - pos_) + " left)");
    const uint8_t* p = data_ + pos_;
    pos_ += n;
    return p;
  }

  uint64_t be(std::size_t n, const char* what) {
    const uint8_t* p = take(n, what);
    uint64_t v = 0;
    for (std::size_t i = 0; i < n; ++i) v = (v << 8) | p[i];
    return v;
  }

  static std::size_t min_size(const Member& m) {
    if (!m.primitive) return 0;
    switch (*m.primitive) {
      case Primitive::kInt8: case Primitive::kByte: case Primitive::kBoolean: return 1;
      case Primitive::kInt16: return 2;
      case Primitive::kInt32: case Primitive::kFloat: return 4;
      case Primitive::kInt64: case Primitive::kDouble: return 8;
      case Primitive::kString: return 5;
    }
    return 1;
  }

  void decode_array(const Member& m, const std::vector<int64_t>& counts, std::size_t dim, std::string& out,
                    int depth) {
    const int64_t n = counts[dim];
    // A count larger than the remaining bytes could hold is corrupt: stop
    // before looping over it.
    double elems = static_cast<double>(n);  // double: a product of corrupt counts must not overflow
    for (std::size_t k = dim + 1; k < counts.size(); ++k) elems *= static_cast<double>(std::max<int64_t>(counts[k], 1));
    const std::size_t unit = std::max<std::size_t>(min_size(m), 1);
    if (n > 0 && elems > static_cast<double>((size_ - pos_) / unit + (min_size(m) == 0 ? 1 : 0)))
      fail(m.name + ": " + std::to_string(n) + " elements do not fit in the " + std::to_string(size_ - pos_) +
           " bytes left");
    out += '[';
    for (int64_t i = 0; i < n; ++i) {
      if (i) out += ',';
      if (dim + 1 < counts.size())
        decode_array(m, counts, dim + 1, out, depth);
      else
        decode_value(m, out, depth);
    }
    out += ']';
  }

  // Appends one value; returns it when it is an integer (for dimensions).
  int64_t decode_value(const Member& m, std::string& out, int depth) {
    if (!m.primitive) {
      decode_struct(*reg_.find(m.type), out, depth + 1);
      return 0;
    }
    switch (*m.primitive) {
      case Primitive::kInt8: {
        const auto v = static_cast<int8_t>(be(1, "int8_t"));
        append_number(out, static_cast<int>(v));
        return v;
      }
      case Primitive::kByte: {
        const auto v = static_cast<uint8_t>(be(1, "byte"));
        append_number(out, static_cast<int>(v));
        return v;
      }
      case Primitive::kBoolean: {
        const auto v = static_cast<int8_t>(be(1, "boolean"));
        out += v ? "true" : "false";
        return v;
      }
      case Primitive::kInt16: {
        const auto v = static_cast<int16_t>(be(2, "int16_t"));
        append_number(out, v);
        return v;
      }
      case Primitive::kInt32: {
        const auto v = static_cast<int32_t>(be(4, "int32_t"));
        append_number(out, v);
        return v;
      }
      case Primitive::kInt64: {
        const auto v = static_cast<int64_t>(be(8, "int64_t"));
        append_number(out, v);
        return v;
      }
      case Primitive::kFloat: {
        const auto bits = static_cast<uint32_t>(be(4, "float"));
        float v;
        std::memcpy(&v, &bits, 4);
        append_floating(out, v);
        return 0;
      }
      case Primitive::kDouble: {
        const uint64_t bits = be(8, "double");
        double v;
        std::memcpy(&v, &bits, 8);
        append_floating(out, v);
        return 0;
      }
      case Primitive::kString: {
        const auto len = static_cast<int32_t>(be(4, "string length"));
        if (len < 1) fail(m.name + ": string length " + std::to_string(len) + " (must include the NUL)");
        const uint8_t* p = take(static_cast<std::size_t>(len), "string");
        if (p[len - 1] != 0) fail(m.name + ": string is not NUL-terminated");
        append_string(out, std::string_view(reinterpret_cast<const char*>(p), static_cast<std::size_t>(len - 1)));
        return 0;
      }
    }
    return 0;
  }

  const Registry& reg_;
  const uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

}  // namespace

Decoded decode(const Registry& registry, const Struct& s, const uint8_t* data, std::size_t size) {
  Decoder d(registry, data, size);
  d.skip_fingerprint(s);
  Decoded out;
  d.decode_struct(s, out.json, 0);
  out.consumed = d.pos();
  return out;
}

void append_string(std::string& out, std::string_view s) {
  out += '"';
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c >= 0x80) {
      const std::size_t n = utf8_length(s, i);
      if (n == 0) {  // not UTF-8: keep the byte, as the Latin-1 code point
        append_u00(out, c);
        ++i;
      } else {
        out.append(s.substr(i, n));
        i += n;
      }
      continue;
    }
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (c < 0x20 || c == 0x7f) append_u00(out, c); else out += static_cast<char>(c);
    }
    ++i;
  }
  out += '"';
}

void append_double(std::string& out, double v) { append_floating(out, v); }
void append_float(std::string& out, float v) { append_floating(out, v); }

}  // namespace ssm::logger::lcm_json
