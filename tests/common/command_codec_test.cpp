// The shared SSM_COMMAND codec: every field survives the LCM round trip, a
// command signed by MessageSigner verifies on the received bytes, and bad
// input fails closed.
#include "ssm/common/command_codec.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "common/auth_test_util.hpp"
#include "ssm/common/signed_channel.hpp"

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

ssm::ssm_command_t wire_round_trip(const std::vector<std::uint8_t>& buf) {
  ssm::ssm_command_t back;
  // lcm-gen's decode reads the hash through an out-parameter GCC cannot follow once inlined.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
  const int decoded = back.decode(buf.data(), 0, static_cast<int>(buf.size()));
#pragma GCC diagnostic pop
  EXPECT_EQ(decoded, static_cast<int>(buf.size()));
  return back;
}

TEST(CommandCodec, OpNumbersAreTheLcmConstants) {
  core::CommandFields c = slow_command();
  c.op = core::CommandOp::kResume;
  EXPECT_EQ(encode_command(c).op, ssm::ssm_command_t::OP_RESUME);
  c.op = core::CommandOp::kSlow;
  EXPECT_EQ(encode_command(c).op, ssm::ssm_command_t::OP_SLOW);
  c.op = core::CommandOp::kStop;
  EXPECT_EQ(encode_command(c).op, ssm::ssm_command_t::OP_STOP);
}

TEST(CommandCodec, EncodeIsUnsignedWithTheTrailerFromTheFields) {
  const ssm::ssm_command_t msg = encode_command(slow_command());
  EXPECT_EQ(msg.sender, "ssm_monitor");
  EXPECT_EQ(msg.sender_seq, 42);
  EXPECT_EQ(msg.sent_utime, 1'700'000'000'123'456);
  EXPECT_TRUE(std::all_of(std::begin(msg.auth_tag), std::end(msg.auth_tag), [](std::uint8_t b) { return b == 0; }));
}

TEST(CommandCodec, SignedRoundTripKeepsEveryFieldAndVerifies) {
  ssm::ssm_command_t msg = encode_command(slow_command());
  MessageSigner signer("ssm_monitor", test_key(), 1000);
  signer.sign(msg, 1'700'000'000'200'000);
  const std::vector<std::uint8_t> buf = signer.bytes();
  const std::vector<core::AuthKey> keys{test_key()};
  EXPECT_EQ(check_bytes(buf.data(), buf.size(), keys), core::TagCheck::kValid);

  const DecodedCommand d = decode_command(wire_round_trip(buf));
  EXPECT_TRUE(d.op_known);
  EXPECT_EQ(d.fields.utime, 1'700'000'000'123'456);
  EXPECT_EQ(d.fields.seq, 1001);  // the signer's sequence, not the field's 42
  EXPECT_EQ(d.fields.sender, "ssm_monitor");
  EXPECT_EQ(d.fields.op, core::CommandOp::kSlow);
  EXPECT_EQ(d.fields.speed_limit_m_s, 0.25);
  EXPECT_EQ(d.fields.reason, "track 7 within 1.2 m");
  EXPECT_EQ(d.fields.object_id, 7);
  EXPECT_EQ(d.fields.robot_circle, "wrist");
}

TEST(CommandCodec, AlteredFieldBreaksTheTag) {
  ssm::ssm_command_t msg = encode_command(slow_command());
  MessageSigner signer("ssm_monitor", test_key(), 0);
  signer.sign(msg, 1'700'000'000'200'000);
  msg.speed_limit_m_s = 1.5;  // an attacker raising the cap, re-encoding with the old tag
  std::vector<std::uint8_t> buf(static_cast<std::size_t>(msg.getEncodedSize()));
  msg.encode(buf.data(), 0, static_cast<int>(buf.size()));
  const std::vector<core::AuthKey> keys{test_key()};
  EXPECT_EQ(check_bytes(buf.data(), buf.size(), keys), core::TagCheck::kInvalid);
}

TEST(CommandCodec, UnknownOpIsReadAsStop) {
  ssm::ssm_command_t msg = encode_command(slow_command());
  msg.op = 9;
  const DecodedCommand d = decode_command(msg);
  EXPECT_FALSE(d.op_known);
  EXPECT_EQ(d.fields.op, core::CommandOp::kStop);
}

}  // namespace
}  // namespace ssm::common
