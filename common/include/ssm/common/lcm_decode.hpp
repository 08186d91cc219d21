#pragma once
// Decoding an LCM message that anyone on the network may have sent. lcm-gen's
// decode returns -1 for most bad input, but a negative array length makes it
// resize a std::vector to a huge size, which throws (std::length_error,
// std::bad_alloc). Decoding comes before the signature check (the tag covers
// the encoding), so an unauthenticated sender could otherwise crash any
// consumer with one message. Every process and tool decodes through this.
#include <cstddef>
#include <exception>

namespace ssm::common {

// True when `data` is one whole, well-formed Msg; false (never throws) otherwise.
template <typename Msg>
bool decode_lcm(Msg& msg, const void* data, std::size_t size) noexcept {
  try {
    return msg.decode(data, 0, static_cast<int>(size)) >= 0;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace ssm::common
