#include "ssm/core/message_auth.hpp"

#include <sodium.h>

#include <algorithm>

namespace ssm::core {

namespace {
constexpr std::array<std::uint8_t, kAuthTagBytes> kZeroTag{};
}

AuthTag tag_of_encoding(std::span<const std::uint8_t> encoded, const AuthKey& key) {
  AuthTag tag{};
  if (encoded.size() < kAuthTagBytes) return tag;
  crypto_auth_hmacsha256_state st;
  crypto_auth_hmacsha256_init(&st, key.data(), key.size());
  crypto_auth_hmacsha256_update(&st, encoded.data(), encoded.size() - kAuthTagBytes);
  crypto_auth_hmacsha256_update(&st, kZeroTag.data(), kZeroTag.size());
  crypto_auth_hmacsha256_final(&st, tag.data());
  sodium_memzero(&st, sizeof st);
  return tag;
}

void sign_encoding(std::span<std::uint8_t> encoded, const AuthKey& key) {
  if (encoded.size() < kAuthTagBytes) return;
  const AuthTag tag = tag_of_encoding(encoded, key);
  std::copy(tag.begin(), tag.end(), encoded.end() - static_cast<std::ptrdiff_t>(kAuthTagBytes));
}

const char* to_string(TagCheck t) {
  switch (t) {
    case TagCheck::kUnsigned: return "unsigned";
    case TagCheck::kValid: return "valid";
    case TagCheck::kInvalid: return "invalid";
  }
  return "?";
}

TagCheck check_encoding(std::span<const std::uint8_t> encoded, std::span<const AuthKey> keys) {
  if (encoded.size() < kAuthTagBytes) return TagCheck::kInvalid;
  const std::uint8_t* tag = encoded.data() + encoded.size() - kAuthTagBytes;
  if (sodium_is_zero(tag, kAuthTagBytes)) return TagCheck::kUnsigned;
  for (const AuthKey& key : keys) {
    const AuthTag expected = tag_of_encoding(encoded, key);
    if (sodium_memcmp(expected.data(), tag, kAuthTagBytes) == 0) return TagCheck::kValid;
  }
  return TagCheck::kInvalid;
}

}  // namespace ssm::core
