#pragma once
// Recognisable HMAC keys for the logger's authentication tests (verify, resign).
#include <cstdint>

#include "ssm/core/base/message_auth.hpp"

namespace ssm::testing {

// Every byte `fill`.
inline core::AuthKey key_of(std::uint8_t fill) {
  core::AuthKey k;
  k.fill(fill);
  return k;
}

}  // namespace ssm::testing
