#include "ssm/core/devices/sim_controller_protocol.hpp"

#include <gtest/gtest.h>

namespace ssm::core::controller {
namespace {

BridgeLine ok(std::string_view line) {
  auto r = parse_bridge_line(line);
  if (auto* e = std::get_if<LineError>(&r)) ADD_FAILURE() << line << ": " << e->why;
  return std::holds_alternative<BridgeLine>(r) ? std::get<BridgeLine>(r) : BridgeLine{};
}

LineError err(std::string_view line) {
  auto r = parse_bridge_line(line);
  EXPECT_TRUE(std::holds_alternative<LineError>(r)) << line;
  return std::holds_alternative<LineError>(r) ? std::get<LineError>(r) : LineError{};
}

TEST(SimControllerProtocol, ParsesBridgeLines) {
  EXPECT_EQ(ok("HB 1").op, BridgeOp::kHeartbeat);
  EXPECT_EQ(ok("STOP 4\r").op, BridgeOp::kStop);
  EXPECT_EQ(ok("RESUME  2").seq, 2);
  const auto s = ok("SLOW 3 0.25");
  EXPECT_EQ(s.op, BridgeOp::kSlow);
  EXPECT_DOUBLE_EQ(s.limit_m_s, 0.25);
  EXPECT_DOUBLE_EQ(ok("SLOW 3 1e-1").limit_m_s, 0.1);
}

TEST(SimControllerProtocol, RejectsBadLinesWithSeqWhenReadable) {
  EXPECT_EQ(err("SLOW 17 -1").seq.value_or(-1), 17);
  EXPECT_EQ(err("SLOW 17 nan").why, "bad limit");
  EXPECT_EQ(err("SLOW 17 inf").why, "bad limit");
  EXPECT_EQ(err("SLOW 17").why, "wrong number of tokens");
  EXPECT_EQ(err("STOP 5 6").seq.value_or(-1), 5);
  EXPECT_FALSE(err("STOP x").seq.has_value());
  EXPECT_EQ(err("stop 5").why, "unknown keyword");
  EXPECT_EQ(err("JUMP 9").seq.value_or(-1), 9);
  EXPECT_FALSE(err("").seq.has_value());
  EXPECT_EQ(err(std::string(1100, 'A')).why, "line too long");
}

TEST(SimControllerProtocol, FormatsHelloStateAck) {
  EXPECT_EQ(format_hello("rail7", 7), "HELLO 1 rail7 7\n");
  EXPECT_EQ(format_ack(3, true), "ACK 3 OK\n");
  EXPECT_EQ(format_ack(17, false, "bad limit"), "ACK 17 ERR bad limit\n");
  StateLine s;
  s.seq = 2;
  s.time_s = 12.012;
  s.x = -1.0;
  s.z = 1.37078;
  s.roll = 3.141593;
  s.joints = {-1.078275, 1.570796};
  s.shoulder = 1;
  s.elbow = 1;
  s.speed_m_s = 0.5;
  s.override_value = 1.0;
  s.motion = "RUNNING";
  EXPECT_EQ(format_state(s),
            "STATE 2 12.012000 -1.000000 0.000000 1.370780 3.141593 0.000000 0.000000 2 -1.078275 1.570796 "
            "1 1 0 0 0.500000 1.000000 RUNNING\n");
}

TEST(SimControllerProtocol, SplitsLinesAndDropsOverlongOnes) {
  LineSplitter sp;
  sp.feed("HB 1\nSTO");
  bool too_long = false;
  EXPECT_EQ(sp.next(too_long).value_or("?"), "HB 1");
  EXPECT_FALSE(sp.next(too_long).has_value());
  sp.feed("P 2\n" + std::string(2000, 'x') + "\nHB 3\n");
  EXPECT_EQ(sp.next(too_long).value_or("?"), "STOP 2");
  EXPECT_FALSE(too_long);
  EXPECT_EQ(sp.next(too_long).value_or("?"), "");
  EXPECT_TRUE(too_long);
  EXPECT_EQ(sp.next(too_long).value_or("?"), "HB 3");
  EXPECT_FALSE(too_long);
}

}  // namespace
}  // namespace ssm::core::controller
