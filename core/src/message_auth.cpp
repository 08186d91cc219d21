#include "ssm/core/message_auth.hpp"

#include <openssl/core_names.h>
#include <openssl/evp.h>
#include <openssl/params.h>
#include <sodium.h>

#include <algorithm>
#include <memory>

namespace ssm::core {

namespace {

constexpr std::array<std::uint8_t, kAuthTagBytes> kZeroTag{};

// OpenSSL's HMAC implementation, looked up once (an immutable library handle).
EVP_MAC* hmac_algorithm() {
  static EVP_MAC* const mac = EVP_MAC_fetch(nullptr, "HMAC", nullptr);
  return mac;
}

}  // namespace

AuthTag tag_of_encoding(std::span<const std::uint8_t> encoded, const AuthKey& key) {
  AuthTag tag{};
  if (encoded.size() < kAuthTagBytes) return tag;
  const std::unique_ptr<EVP_MAC_CTX, decltype(&EVP_MAC_CTX_free)> ctx(EVP_MAC_CTX_new(hmac_algorithm()),
                                                                      &EVP_MAC_CTX_free);
  char digest[] = "SHA256";
  const OSSL_PARAM params[] = {OSSL_PARAM_construct_utf8_string(OSSL_MAC_PARAM_DIGEST, digest, 0),
                               OSSL_PARAM_construct_end()};
  std::size_t len = 0;
  // A failure leaves an all-zero tag, which never verifies (it reads as unsigned).
  if (!ctx || EVP_MAC_init(ctx.get(), key.data(), key.size(), params) != 1 ||
      EVP_MAC_update(ctx.get(), encoded.data(), encoded.size() - kAuthTagBytes) != 1 ||
      EVP_MAC_update(ctx.get(), kZeroTag.data(), kZeroTag.size()) != 1 ||
      EVP_MAC_final(ctx.get(), tag.data(), &len, tag.size()) != 1 || len != tag.size())
    tag.fill(0);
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
