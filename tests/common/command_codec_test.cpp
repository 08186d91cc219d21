// The shared SSM_COMMAND codec: what the monitor signs must verify at the
// bridge after the LCM round trip, and bad input must fail closed.
#include "ssm/common/command_codec.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "common/auth_test_util.hpp"

namespace ssm::common {
namespace {

using test::test_key;

core::CommandFields slow_command() {
  core::CommandFields c;
  c.utime = 1'700'000'000'123'456;
  c.seq = 42;
  c.sender = "ssm_monitor";
  c.op = core::CommandOp::kSlow;
  c.speed_limit_m_s = 0.25;
  c.reason = "track 7 within 1.2 m";
  c.object_id = 7;
  c.robot_circle = "wrist";
  return c;
}

TEST(CommandCodec, OpNumbersAreTheLcmConstants) {
  core::CommandFields c = slow_command();
  c.op = core::CommandOp::kResume;
  EXPECT_EQ(encode_command(c, std::nullopt).op, ssm::ssm_command_t::OP_RESUME);
  c.op = core::CommandOp::kSlow;
  EXPECT_EQ(encode_command(c, std::nullopt).op, ssm::ssm_command_t::OP_SLOW);
  c.op = core::CommandOp::kStop;
  EXPECT_EQ(encode_command(c, std::nullopt).op, ssm::ssm_command_t::OP_STOP);
}

TEST(CommandCodec, SignedRoundTripKeepsEveryFieldAndVerifies) {
  const core::CommandFields c = slow_command();
  const core::AuthTag tag = core::sign_command(c, test_key());
  const ssm::ssm_command_t msg = encode_command(c, tag);
  EXPECT_EQ(msg.auth_valid, 1);
  EXPECT_TRUE(std::equal(tag.begin(), tag.end(), std::begin(msg.auth_tag)));

  const DecodedCommand d = decode_command(msg);
  EXPECT_TRUE(d.op_known);
  EXPECT_EQ(d.fields.utime, c.utime);
  EXPECT_EQ(d.fields.seq, 42);
  EXPECT_EQ(d.fields.sender, "ssm_monitor");
  EXPECT_EQ(d.fields.op, core::CommandOp::kSlow);
  EXPECT_EQ(d.fields.speed_limit_m_s, 0.25);
  EXPECT_EQ(d.fields.reason, c.reason);
  EXPECT_EQ(d.fields.object_id, 7);
  EXPECT_EQ(d.fields.robot_circle, "wrist");
  ASSERT_TRUE(d.tag.has_value());
  EXPECT_EQ(*d.tag, tag);
  EXPECT_TRUE(core::tag_matches(d.fields, *d.tag, test_key()));

  // Through the wire encoding too (what really crosses LCM).
  std::vector<std::uint8_t> buf(static_cast<std::size_t>(msg.getEncodedSize()));
  ASSERT_EQ(msg.encode(buf.data(), 0, static_cast<int>(buf.size())), static_cast<int>(buf.size()));
  ssm::ssm_command_t back;
  // lcm-gen's decode reads the hash through an out-parameter GCC cannot follow once inlined.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
  const int decoded = back.decode(buf.data(), 0, static_cast<int>(buf.size()));
#pragma GCC diagnostic pop
  ASSERT_EQ(decoded, static_cast<int>(buf.size()));
  const DecodedCommand d2 = decode_command(back);
  ASSERT_TRUE(d2.tag.has_value());
  EXPECT_TRUE(core::tag_matches(d2.fields, *d2.tag, test_key()));
}

TEST(CommandCodec, UnsignedHasNoTagAndZeroBytes) {
  const ssm::ssm_command_t msg = encode_command(slow_command(), std::nullopt);
  EXPECT_EQ(msg.auth_valid, 0);
  EXPECT_TRUE(std::all_of(std::begin(msg.auth_tag), std::end(msg.auth_tag), [](std::uint8_t b) { return b == 0; }));
  EXPECT_FALSE(decode_command(msg).tag.has_value());
}

TEST(CommandCodec, TagBytesAreIgnoredUnlessAuthValidIsOne) {
  const core::CommandFields c = slow_command();
  ssm::ssm_command_t msg = encode_command(c, core::sign_command(c, test_key()));
  msg.auth_valid = 2;
  EXPECT_FALSE(decode_command(msg).tag.has_value());
}

TEST(CommandCodec, UnknownOpIsReadAsStopAndItsTagNoLongerMatches) {
  core::CommandFields c = slow_command();
  c.op = core::CommandOp::kResume;
  ssm::ssm_command_t msg = encode_command(c, core::sign_command(c, test_key()));
  msg.op = 9;
  const DecodedCommand d = decode_command(msg);
  EXPECT_FALSE(d.op_known);
  EXPECT_EQ(d.fields.op, core::CommandOp::kStop);
  ASSERT_TRUE(d.tag.has_value());
  EXPECT_FALSE(core::tag_matches(d.fields, *d.tag, test_key()));
}

TEST(CommandCodec, AlteredFieldBreaksTheTag) {
  const core::CommandFields c = slow_command();
  ssm::ssm_command_t msg = encode_command(c, core::sign_command(c, test_key()));
  msg.speed_limit_m_s = 1.5;  // an attacker raising the cap
  const DecodedCommand d = decode_command(msg);
  ASSERT_TRUE(d.tag.has_value());
  EXPECT_FALSE(core::tag_matches(d.fields, *d.tag, test_key()));
}

}  // namespace
}  // namespace ssm::common
