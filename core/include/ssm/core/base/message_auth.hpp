#pragma once
// HMAC-SHA256 tags over a message's own LCM encoding (docs/authentication.md).
//
// Every safety message type ends with the same trailer: sender, sender_seq,
// sent_utime, auth_tag[32]. LCM encodes a fixed byte array as its raw bytes
// and the tag is the last field, so the tag is always the last 32 bytes of the
// encoding. The tag is computed over the whole encoding (fingerprint included)
// with those 32 bytes taken as zero: both ends hash the same bytes without
// re-encoding, and a consumer checks the buffer it received as it is.
// Pure: bytes in, tags out (OpenSSL computes the MAC; libsodium compares in constant time).
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace ssm::core::inline base {

inline constexpr std::size_t kAuthKeyBytes = 32;
inline constexpr std::size_t kAuthTagBytes = 32;
using AuthKey = std::array<std::uint8_t, kAuthKeyBytes>;
using AuthTag = std::array<std::uint8_t, kAuthTagBytes>;

// One key with its HMAC state prepared once: a tag then costs only hashing the
// message, with no algorithm look-up, allocation or key setup per message (in a
// running pipeline those cost several times the hashing of a small message,
// with cold caches). Not thread-safe: each signer and input owns its own.
class MacKey {
 public:
  explicit MacKey(const AuthKey& key);
  ~MacKey();
  MacKey(const MacKey& other) : MacKey(other.key_) {}
  MacKey& operator=(const MacKey& other);
  MacKey(MacKey&& other) noexcept;
  MacKey& operator=(MacKey&& other) noexcept;

  // HMAC-SHA256 of `encoded` with its last kAuthTagBytes taken as zeros.
  AuthTag tag_of_encoding(std::span<const std::uint8_t> encoded);
  // Writes the tag into the last kAuthTagBytes of `encoded`.
  void sign_encoding(std::span<std::uint8_t> encoded);
  const AuthKey& key() const { return key_; }

 private:
  AuthKey key_;
  void* ctx_ = nullptr;  // EVP_MAC_CTX with the key set (OpenSSL)
};
std::vector<MacKey> prepare_keys(std::span<const AuthKey> keys);

// HMAC-SHA256 of `encoded` with its last kAuthTagBytes replaced by zeros.
// `encoded` must be at least kAuthTagBytes long.
AuthTag tag_of_encoding(std::span<const std::uint8_t> encoded, const AuthKey& key);

// Writes the tag into the last kAuthTagBytes of `encoded` (signing in place).
void sign_encoding(std::span<std::uint8_t> encoded, const AuthKey& key);

enum class TagCheck : std::int8_t {
  kUnsigned,  // the tag bytes are all zero
  kValid,     // the tag matches one of the keys
  kInvalid,   // a tag that matches no key: a forgery, an altered message or a wrong key
};
const char* to_string(TagCheck t);

// Checks the tag at the end of `encoded` against every key (two during a key
// changeover). Constant-time comparison. A buffer shorter than a tag is kInvalid.
TagCheck check_encoding(std::span<const std::uint8_t> encoded, std::span<MacKey> keys);
// The same with keys prepared for this call only (tools, tests).
TagCheck check_encoding(std::span<const std::uint8_t> encoded, std::span<const AuthKey> keys);

}  // namespace ssm::core::base
