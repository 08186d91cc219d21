#include "ssm/core/base/message_auth.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace ssm::core {
namespace {

// RFC 4231 test case 1 key (20 x 0x0b); HMAC pads keys to the block size with
// zeros, so the same key as 32 bytes gives the same MAC.
AuthKey rfc4231_key() {
  AuthKey k{};
  for (int i = 0; i < 20; ++i) k[static_cast<std::size_t>(i)] = 0x0b;
  return k;
}

std::vector<std::uint8_t> with_tag_slot(const std::string& body, std::uint8_t fill) {
  std::vector<std::uint8_t> b(body.begin(), body.end());
  b.insert(b.end(), kAuthTagBytes, fill);
  return b;
}

std::string hex(const AuthTag& t) {
  static const char* d = "0123456789abcdef";
  std::string s;
  for (auto b : t) {
    s.push_back(d[b >> 4]);
    s.push_back(d[b & 15]);
  }
  return s;
}

TEST(MessageAuth, TagIsHmacSha256OverTheEncodingWithTheTagZeroed) {
  // Expected value from Python's independent hmac module:
  //   hmac.new(b'\x0b'*20, b'Hi There' + bytes(32), hashlib.sha256).hexdigest()
  // (the same call without the 32 zero bytes gives RFC 4231's b0344c61...2cff7).
  const auto buf = with_tag_slot("Hi There", 0xAB);  // whatever the slot holds
  EXPECT_EQ(hex(tag_of_encoding(buf, rfc4231_key())),
            "60461665fb6c02b51e941ed75b487fd2aa99e13a13f135e8b5ebca7f44465d2b");
}

TEST(MessageAuth, SignedBufferChecksValidAndAnyChangedByteBreaksIt) {
  const AuthKey key = rfc4231_key();
  auto buf = with_tag_slot("a laser scan of 1081 beams, more or less", 0);
  sign_encoding(buf, key);
  const std::vector<AuthKey> keys{key};
  EXPECT_EQ(check_encoding(buf, keys), TagCheck::kValid);
  for (std::size_t i = 0; i < buf.size(); ++i) {
    auto altered = buf;
    altered[i] ^= 0x01;
    EXPECT_EQ(check_encoding(altered, keys), TagCheck::kInvalid) << "byte " << i;
  }
}

TEST(MessageAuth, AllZeroTagIsUnsignedAndAShortBufferIsInvalid) {
  const std::vector<AuthKey> keys{rfc4231_key()};
  EXPECT_EQ(check_encoding(with_tag_slot("body", 0), keys), TagCheck::kUnsigned);
  const std::vector<std::uint8_t> short_buf(kAuthTagBytes - 1, 7);
  EXPECT_EQ(check_encoding(short_buf, keys), TagCheck::kInvalid);
}

TEST(MessageAuth, WrongKeyIsInvalidAndEitherOfTwoKeysIsValidDuringAChangeover) {
  AuthKey old_key = rfc4231_key(), new_key = rfc4231_key(), other = rfc4231_key();
  new_key[31] = 1;
  other[0] = 0;
  auto signed_old = with_tag_slot("robot circles", 0), signed_new = signed_old;
  sign_encoding(signed_old, old_key);
  sign_encoding(signed_new, new_key);
  const std::vector<AuthKey> both{old_key, new_key}, only_other{other};
  EXPECT_EQ(check_encoding(signed_old, both), TagCheck::kValid);
  EXPECT_EQ(check_encoding(signed_new, both), TagCheck::kValid);
  EXPECT_EQ(check_encoding(signed_old, only_other), TagCheck::kInvalid);
  EXPECT_EQ(check_encoding(signed_new, std::vector<AuthKey>{old_key}), TagCheck::kInvalid);
}

}  // namespace
}  // namespace ssm::core
