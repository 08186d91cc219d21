#pragma once
// The one HMAC key of the process tests (bridge, monitor, command codec): a
// fixed, recognisable pattern, so that a tag signed in one test verifies in
// another and a test can derive a "wrong" key by changing one byte.
#include <cstdint>

#include "ssm/core/base/message_auth.hpp"

namespace ssm::test {

inline core::AuthKey test_key() {
  core::AuthKey k{};
  for (std::size_t i = 0; i < k.size(); ++i) k[i] = static_cast<std::uint8_t>(3 * i + 1);
  return k;
}

}  // namespace ssm::test
