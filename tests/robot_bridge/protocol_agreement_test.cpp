// Both ends of robot_bridge/PROTOCOL.md agree: what the simulated controller
// (core/devices/sim_controller_protocol.hpp) formats, the bridge (core/devices/robot_line.hpp)
// parses to the same values, and the other way round.
#include <gtest/gtest.h>

#include <cmath>

#include "ssm/core/devices/robot_line.hpp"
#include "ssm/core/devices/sim_controller_protocol.hpp"

namespace ssm {
namespace {

namespace rl = core::robot_line;
namespace ctl = core::controller;

TEST(ProtocolAgreement, SimHelloStateAndAckParseInTheBridge) {
  const auto hello = rl::parse_controller_line(ctl::format_hello("rail7", 7));
  ASSERT_TRUE(hello) << hello.error;
  EXPECT_EQ(std::get<rl::Hello>(*hello.value), (rl::Hello{1, "rail7", 7}));

  ctl::StateLine s;
  s.seq = 42;
  s.time_s = 12.004;
  s.x = -1.0;
  s.y = 0.0;
  s.z = 1.37078;
  s.roll = 3.141593;
  s.joints = {-1.078275, 1.570796, -1.047198, -1.047198, -2.617994, -1.570796, -0.0};
  s.shoulder = 1;
  s.elbow = 1;
  s.turns = -2;
  s.speed_m_s = 0.5;
  s.override_value = 0.5;
  for (const char* motion : {"RUNNING", "SLOW", "PAUSED"}) {
    s.motion = motion;
    const std::string line = ctl::format_state(s);
    const auto p = rl::parse_controller_line(line);
    ASSERT_TRUE(p) << p.error << " in " << line;
    const auto& st = std::get<rl::State>(*p.value);
    EXPECT_EQ(st.seq, 42);
    EXPECT_NEAR(st.time_s, 12.004, 1e-9);
    EXPECT_NEAR(st.tcp_xyz_m[2], 1.37078, 1e-6);
    EXPECT_NEAR(st.tcp_rpy_rad[0], 3.141593, 1e-6);
    ASSERT_EQ(st.joints.size(), 7u);
    EXPECT_NEAR(st.joints[0], -1.078275, 1e-9);
    EXPECT_EQ(st.shoulder, 1);
    EXPECT_EQ(st.turns, -2);
    EXPECT_DOUBLE_EQ(st.speed_m_s, 0.5);
    EXPECT_DOUBLE_EQ(st.override, 0.5);
    EXPECT_STREQ(rl::to_keyword(st.motion), motion);
  }

  const auto ok = rl::parse_controller_line(ctl::format_ack(7, true));
  ASSERT_TRUE(ok) << ok.error;
  EXPECT_EQ(std::get<rl::Ack>(*ok.value), (rl::Ack{7, true, ""}));
  const auto err = rl::parse_controller_line(ctl::format_ack(8, false, "wrong number of tokens"));
  ASSERT_TRUE(err) << err.error;
  EXPECT_EQ(std::get<rl::Ack>(*err.value), (rl::Ack{8, false, "wrong number of tokens"}));
}

TEST(ProtocolAgreement, BridgeLinesParseInTheSim) {
  // Limits whose shortest form has an exponent, too.
  for (const double limit : {0.25, 0.1, 1e-05, 1.5e-7, 123456789.0, 1e22}) {
    const std::string line = rl::format(rl::BridgeLine{rl::BridgeOp::kSlow, 9, limit});
    const auto p = ctl::parse_bridge_line(std::string_view(line).substr(0, line.size() - 1));
    ASSERT_TRUE(std::holds_alternative<ctl::BridgeLine>(p)) << line << ": " << std::get<ctl::LineError>(p).why;
    EXPECT_EQ(std::get<ctl::BridgeLine>(p).op, ctl::BridgeOp::kSlow);
    EXPECT_EQ(std::get<ctl::BridgeLine>(p).seq, 9);
    EXPECT_EQ(std::get<ctl::BridgeLine>(p).limit_m_s, limit) << line;
  }
  const std::pair<rl::BridgeOp, ctl::BridgeOp> ops[] = {{rl::BridgeOp::kHeartbeat, ctl::BridgeOp::kHeartbeat},
                                                        {rl::BridgeOp::kStop, ctl::BridgeOp::kStop},
                                                        {rl::BridgeOp::kResume, ctl::BridgeOp::kResume}};
  for (const auto& [b, c] : ops) {
    std::string line = rl::format(rl::BridgeLine{b, 123456789012, 0.0});
    line.pop_back();
    const auto p = ctl::parse_bridge_line(line);
    ASSERT_TRUE(std::holds_alternative<ctl::BridgeLine>(p)) << line;
    EXPECT_EQ(std::get<ctl::BridgeLine>(p).op, c);
    EXPECT_EQ(std::get<ctl::BridgeLine>(p).seq, 123456789012);
  }
}

TEST(ProtocolAgreement, BothEndsRefuseTheSameBadBridgeLines) {
  for (const char* bad : {"SLOW 3 nan", "SLOW 3 inf", "SLOW 3 0", "SLOW 3 -0.5", "SLOW 3 0x10", "SLOW 3 +0.5",
                          "SLOW 3", "HB 3 4", "HB", "HB x", "STOP 3.5", "RESUME -", "FOO 3", "hb 3"}) {
    SCOPED_TRACE(bad);
    EXPECT_FALSE(rl::parse_bridge_line(bad));
    EXPECT_TRUE(std::holds_alternative<ctl::LineError>(ctl::parse_bridge_line(bad)));
  }
}

}  // namespace
}  // namespace ssm
