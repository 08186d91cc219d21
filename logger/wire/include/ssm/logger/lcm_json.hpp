#pragma once
// Schema-driven decoding of LCM payloads into JSON values, for any type the
// registry knows. Every field appears under its .lcm name, in .lcm order;
// arrays are JSON arrays (nested for 2-D); byte arrays are arrays of 0..255;
// integers (int64 stamps too) are exact; a float is the double of its
// shortest decimal form (so it is written as 0.1, not 0.10000000149011612).
// Non-finite floats stay NaN / infinity in the value: written out they are
// null (docs/json.md). Strings are kept as sent; the writer makes them UTF-8.
#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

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
  nlohmann::ordered_json msg;  // the "msg" object
  std::size_t consumed = 0;    // bytes used, fingerprint included
};

// Decodes a whole payload (fingerprint first) of struct `s`. Throws
// DecodeError on a wrong fingerprint, a short payload or a bad length.
Decoded decode(const lcm_schema::Registry& registry, const lcm_schema::Struct& s,
               const uint8_t* data, std::size_t size);

}  // namespace ssm::logger::lcm_json
