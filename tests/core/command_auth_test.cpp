#include "ssm/core/command_auth.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace ssm::core {
namespace {

AuthKey counting_key() {
  AuthKey k{};
  for (std::size_t i = 0; i < k.size(); ++i) k[i] = static_cast<std::uint8_t>(i);
  return k;
}

CommandFields resume_at(TimeUs t, std::int64_t seq) {
  CommandFields c;
  c.utime = t;
  c.seq = seq;
  c.sender = "ssm_monitor";
  c.op = CommandOp::kResume;
  c.speed_limit_m_s = 0.5;
  c.reason = "clear";
  c.object_id = -1;
  c.robot_circle = "";
  return c;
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

TEST(CommandAuth, CanonicalBytesLayout) {
  const auto b = canonical_bytes(resume_at(1, 2));
  // "ssm_command_t/1" + utime(8) + seq(8) + sender(8+11) + op(1) + limit(8) +
  // reason(8+5) + object(8) + circle(8+0)
  EXPECT_EQ(b.size(), 15u + 8 + 8 + 19 + 1 + 8 + 13 + 8 + 8);
  EXPECT_EQ(b[15 + 7], 1);   // utime, big-endian
  EXPECT_EQ(b[23 + 7], 2);   // seq
}

TEST(CommandAuth, TagMatchesAnIndependentHmacSha256) {
  // Expected value computed independently with
  //   printf '<canonical bytes>' | openssl dgst -sha256 -mac HMAC -macopt hexkey:000102...1f
  const AuthTag tag = sign_command(resume_at(1'700'000'000'000'000, 42), counting_key());
  EXPECT_EQ(hex(tag), "f78d176f77f9721437038db03f78990619e34f22b6ad1ad007bf6a1e93fff68e");
}

TEST(CommandAuth, AnyChangedFieldBreaksTheTag) {
  const AuthKey key = counting_key();
  const CommandFields c = resume_at(1000, 1);
  const AuthTag tag = sign_command(c, key);
  EXPECT_TRUE(tag_matches(c, tag, key));
  auto changed = c;
  changed.speed_limit_m_s = 2.0;
  EXPECT_FALSE(tag_matches(changed, tag, key));
  changed = c;
  changed.op = CommandOp::kSlow;
  EXPECT_FALSE(tag_matches(changed, tag, key));
  changed = c;
  changed.seq = 2;
  EXPECT_FALSE(tag_matches(changed, tag, key));
  AuthKey other = key;
  other[0] ^= 1;
  EXPECT_FALSE(tag_matches(c, tag, other));
}

TEST(CommandAuth, ParseKeyHex) {
  const auto k = parse_key_hex("# cell key\n000102030405060708090a0b0c0d0e0f\n101112131415161718191A1B1C1D1E1F\n");
  ASSERT_TRUE(k);
  EXPECT_EQ(*k, counting_key());
  EXPECT_FALSE(parse_key_hex("0011"));
  EXPECT_FALSE(parse_key_hex(std::string(63, 'a') + "g"));
}

TEST(CommandAuth, LoadKeyFileErrorsNameTheFile) {
  std::string error;
  EXPECT_FALSE(load_key_file("/nonexistent.key", error));
  EXPECT_NE(error.find("/nonexistent.key"), std::string::npos);
  const std::string path = ::testing::TempDir() + "/short.key";
  std::ofstream(path) << "abcd\n";
  EXPECT_FALSE(load_key_file(path, error));
  EXPECT_NE(error.find("64 hexadecimal digits"), std::string::npos);
}

TEST(CommandAuth, AuthenticatorRejectsUnsignedForgedStaleFutureAndReplayed) {
  const AuthKey key = counting_key();
  CommandAuthenticator auth(key, {500'000, 200'000});
  const TimeUs now = 10'000'000;
  auto c = resume_at(now - 1000, 7);
  EXPECT_EQ(auth.check(c, std::nullopt, now), AuthVerdict::kUnsigned);
  AuthTag forged = sign_command(c, key);
  forged[3] ^= 0x40;
  EXPECT_EQ(auth.check(c, forged, now), AuthVerdict::kBadTag);
  EXPECT_EQ(auth.check(c, sign_command(c, key), now), AuthVerdict::kAccepted);
  // The same message again is a replay, and so is any lower sequence number.
  EXPECT_EQ(auth.check(c, sign_command(c, key), now), AuthVerdict::kReplayed);
  auto older = resume_at(now - 500, 6);
  EXPECT_EQ(auth.check(older, sign_command(older, key), now), AuthVerdict::kReplayed);
  auto stale = resume_at(now - 600'000, 8);
  EXPECT_EQ(auth.check(stale, sign_command(stale, key), now), AuthVerdict::kStale);
  auto future = resume_at(now + 300'000, 9);
  EXPECT_EQ(auth.check(future, sign_command(future, key), now), AuthVerdict::kFromFuture);
  auto next = resume_at(now, 10);
  EXPECT_EQ(auth.check(next, sign_command(next, key), now), AuthVerdict::kAccepted);
  EXPECT_STREQ(to_string(AuthVerdict::kReplayed), "replayed");
}

}  // namespace
}  // namespace ssm::core
