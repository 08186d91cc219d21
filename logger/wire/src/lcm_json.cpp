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
using Json = nlohmann::ordered_json;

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

// The double nearest to the float's shortest decimal form: JSON numbers are
// doubles, and 0.1f as a double would print as 0.10000000149011612.
double short_double(float v) {
  if (!std::isfinite(v)) return static_cast<double>(v);
  char buf[32];
  const auto end = std::to_chars(buf, buf + sizeof buf, v).ptr;
  double d = 0.0;
  std::from_chars(buf, end, d);
  return d;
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

  Json decode_struct(const Struct& s, int depth) {
    if (depth > 64) fail("types nested more than 64 deep");
    // Values of the scalar integer members, for variable dimensions.
    std::vector<std::pair<const std::string*, int64_t>> ints;
    Json out = Json::object();
    // Members are unique by the schema: append them without a look-up.
    auto& members = out.get_ref<Json::object_t&>();
    members.reserve(s.members.size());
    for (const Member& m : s.members) {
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
        int64_t v = 0;
        members.emplace_back(m.name, decode_value(m, depth, &v));
        if (m.primitive && *m.primitive != Primitive::kString && *m.primitive != Primitive::kFloat &&
            *m.primitive != Primitive::kDouble)
          ints.emplace_back(&m.name, v);
      } else {
        members.emplace_back(m.name, decode_array(m, counts, 0, depth));
      }
    }
    return out;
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

  Json decode_array(const Member& m, const std::vector<int64_t>& counts, std::size_t dim, int depth) {
    const int64_t n = counts[dim];
    // A count larger than the remaining bytes could hold is corrupt: stop
    // before looping over it.
    double elems = static_cast<double>(n);  // double: a product of corrupt counts must not overflow
    for (std::size_t k = dim + 1; k < counts.size(); ++k) elems *= static_cast<double>(std::max<int64_t>(counts[k], 1));
    const std::size_t unit = std::max<std::size_t>(min_size(m), 1);
    if (n > 0 && elems > static_cast<double>((size_ - pos_) / unit + (min_size(m) == 0 ? 1 : 0)))
      fail(m.name + ": " + std::to_string(n) + " elements do not fit in the " + std::to_string(size_ - pos_) +
           " bytes left");
    Json out = Json::array();
    auto& elements = out.get_ref<Json::array_t&>();
    elements.reserve(static_cast<std::size_t>(std::max<int64_t>(n, 0)));
    for (int64_t i = 0; i < n; ++i)
      elements.push_back(dim + 1 < counts.size() ? decode_array(m, counts, dim + 1, depth) : decode_value(m, depth));
    return out;
  }

  // One value; `*as_int` is set to it when it is an integer (for dimensions).
  Json decode_value(const Member& m, int depth, int64_t* as_int = nullptr) {
    int64_t unused = 0;
    int64_t& iv = as_int ? *as_int : unused;
    if (!m.primitive) return decode_struct(*reg_.find(m.type), depth + 1);
    switch (*m.primitive) {
      case Primitive::kInt8: return iv = static_cast<int8_t>(be(1, "int8_t"));
      case Primitive::kByte: return iv = static_cast<uint8_t>(be(1, "byte"));
      case Primitive::kBoolean: return (iv = static_cast<int8_t>(be(1, "boolean"))) != 0;
      case Primitive::kInt16: return iv = static_cast<int16_t>(be(2, "int16_t"));
      case Primitive::kInt32: return iv = static_cast<int32_t>(be(4, "int32_t"));
      case Primitive::kInt64: return iv = static_cast<int64_t>(be(8, "int64_t"));
      case Primitive::kFloat: {
        const auto bits = static_cast<uint32_t>(be(4, "float"));
        float v;
        std::memcpy(&v, &bits, 4);
        return short_double(v);
      }
      case Primitive::kDouble: {
        const uint64_t bits = be(8, "double");
        double v;
        std::memcpy(&v, &bits, 8);
        return v;
      }
      case Primitive::kString: {
        const auto len = static_cast<int32_t>(be(4, "string length"));
        if (len < 1) fail(m.name + ": string length " + std::to_string(len) + " (must include the NUL)");
        const uint8_t* p = take(static_cast<std::size_t>(len), "string");
        if (p[len - 1] != 0) fail(m.name + ": string is not NUL-terminated");
        return std::string(reinterpret_cast<const char*>(p), static_cast<std::size_t>(len - 1));
      }
    }
    return nullptr;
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
  out.msg = d.decode_struct(s, 0);
  out.consumed = d.pos();
  return out;
}

}  // namespace ssm::logger::lcm_json
