#pragma once
// Schema-driven decoding of LCM payloads into JSON text, for any type the
// registry knows. Every field appears under its .lcm name; arrays are JSON
// arrays (nested for 2-D); byte arrays are arrays of 0..255; int64 values
// are exact decimal integers. JSON has no NaN or infinity, so non-finite
// floats are written as the strings "nan", "inf" and "-inf".
#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "ssm/logger/lcm_schema.hpp"

namespace ssm::logger::lcm_json {

// A payload that does not match its schema, with the byte offset (from the
// start of the payload, fingerprint included) where decoding stopped.
class DecodeError : public std::runtime_error {
 public:
  DecodeError(const std::string& what, std::size_t offset)
      : std::runtime_error(what + " at payload offset " + std::to_string(offset)), offset_(offset) {}
  std::size_t offset() const { return offset_; }

 private:
  std::size_t offset_;
};

// The big-endian fingerprint that starts every LCM payload; empty when the
// payload is shorter than 8 bytes.
std::optional<uint64_t> read_fingerprint(const uint8_t* data, std::size_t size);
std::string fingerprint_hex(uint64_t fingerprint);  // "0x" + 16 hex digits

struct Decoded {
  std::string json;            // the "msg" object
  std::size_t consumed = 0;    // bytes used, fingerprint included
};

// Decodes a whole payload (fingerprint first) of struct `s`. Throws
// DecodeError on a wrong fingerprint, a short payload or a bad length.
Decoded decode(const lcm_schema::Registry& registry, const lcm_schema::Struct& s,
               const uint8_t* data, std::size_t size);

// JSON text helpers, also used for the envelope of each dumped event.
void append_string(std::string& out, std::string_view s);  // quoted, escaped, valid UTF-8
void append_double(std::string& out, double v);            // shortest round-trip form
void append_float(std::string& out, float v);

}  // namespace ssm::logger::lcm_json
