#include "ssm/core/base/message_auth.hpp"

#include <openssl/core_names.h>
#include <openssl/evp.h>
#include <openssl/params.h>
#include <sodium.h>

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace ssm::core::inline base {

namespace {

constexpr std::array<std::uint8_t, kAuthTagBytes> kZeroTag{};

// OpenSSL's HMAC implementation, looked up once (an immutable library handle).
EVP_MAC* hmac_algorithm() {
  static EVP_MAC* const mac = EVP_MAC_fetch(nullptr, "HMAC", nullptr);
  return mac;
}

EVP_MAC_CTX* as_ctx(void* p) { return static_cast<EVP_MAC_CTX*>(p); }

}  // namespace

MacKey::MacKey(const AuthKey& key) : key_(key) {
  EVP_MAC_CTX* ctx = EVP_MAC_CTX_new(hmac_algorithm());
  char digest[] = "SHA256";
  const OSSL_PARAM params[] = {OSSL_PARAM_construct_utf8_string(OSSL_MAC_PARAM_DIGEST, digest, 0),
                               OSSL_PARAM_construct_end()};
  if (ctx == nullptr || EVP_MAC_init(ctx, key_.data(), key_.size(), params) != 1) {
    EVP_MAC_CTX_free(ctx);
    throw std::runtime_error("OpenSSL cannot set up HMAC-SHA256");
  }
  ctx_ = ctx;
}

MacKey::~MacKey() { EVP_MAC_CTX_free(as_ctx(ctx_)); }

MacKey& MacKey::operator=(const MacKey& other) {
  if (this != &other) *this = MacKey(other.key_);
  return *this;
}

MacKey::MacKey(MacKey&& other) noexcept : key_(other.key_), ctx_(std::exchange(other.ctx_, nullptr)) {}

MacKey& MacKey::operator=(MacKey&& other) noexcept {
  std::swap(key_, other.key_);
  std::swap(ctx_, other.ctx_);
  return *this;
}

AuthTag MacKey::tag_of_encoding(std::span<const std::uint8_t> encoded) {
  AuthTag tag{};
  if (encoded.size() < kAuthTagBytes || ctx_ == nullptr) return tag;
  EVP_MAC_CTX* ctx = as_ctx(ctx_);
  std::size_t len = 0;
  // Init without a key restarts from the keyed state. A failure leaves an
  // all-zero tag, which never verifies (it reads as unsigned).
  if (EVP_MAC_init(ctx, nullptr, 0, nullptr) != 1 ||
      EVP_MAC_update(ctx, encoded.data(), encoded.size() - kAuthTagBytes) != 1 ||
      EVP_MAC_update(ctx, kZeroTag.data(), kZeroTag.size()) != 1 ||
      EVP_MAC_final(ctx, tag.data(), &len, tag.size()) != 1 || len != tag.size())
    tag.fill(0);
  return tag;
}

void MacKey::sign_encoding(std::span<std::uint8_t> encoded) {
  if (encoded.size() < kAuthTagBytes) return;
  const AuthTag tag = tag_of_encoding(encoded);
  std::copy(tag.begin(), tag.end(), encoded.end() - static_cast<std::ptrdiff_t>(kAuthTagBytes));
}

std::vector<MacKey> prepare_keys(std::span<const AuthKey> keys) {
  std::vector<MacKey> out;
  out.reserve(keys.size());
  for (const AuthKey& k : keys) out.emplace_back(k);
  return out;
}

AuthTag tag_of_encoding(std::span<const std::uint8_t> encoded, const AuthKey& key) {
  return MacKey(key).tag_of_encoding(encoded);
}

void sign_encoding(std::span<std::uint8_t> encoded, const AuthKey& key) { MacKey(key).sign_encoding(encoded); }

const char* to_string(TagCheck t) {
  switch (t) {
    case TagCheck::kUnsigned: return "unsigned";
    case TagCheck::kValid: return "valid";
    case TagCheck::kInvalid: return "invalid";
  }
  return "?";
}

TagCheck check_encoding(std::span<const std::uint8_t> encoded, std::span<MacKey> keys) {
  if (encoded.size() < kAuthTagBytes) return TagCheck::kInvalid;
  const std::uint8_t* tag = encoded.data() + encoded.size() - kAuthTagBytes;
  if (sodium_is_zero(tag, kAuthTagBytes)) return TagCheck::kUnsigned;
  for (MacKey& key : keys) {
    const AuthTag expected = key.tag_of_encoding(encoded);
    if (sodium_memcmp(expected.data(), tag, kAuthTagBytes) == 0) return TagCheck::kValid;
  }
  return TagCheck::kInvalid;
}

TagCheck check_encoding(std::span<const std::uint8_t> encoded, std::span<const AuthKey> keys) {
  std::vector<MacKey> prepared = prepare_keys(keys);
  return check_encoding(encoded, std::span<MacKey>(prepared));
}

}  // namespace ssm::core::base
