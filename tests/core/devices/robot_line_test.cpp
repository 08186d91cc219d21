#include "ssm/core/devices/robot_line.hpp"

#include <gtest/gtest.h>

#include <random>

namespace ssm::core::robot_line {
namespace {

// The STATE line of PROTOCOL.md's example session (rail7 at TCP x = -1).
const char* kExampleState =
    "STATE 1 12.004 -1.000000 0.000000 1.370780 3.141593 0.000000 0.000000 7 -1.078275 1.570796 "
    "-1.047198 -1.047198 -2.617994 -1.570796 0.000000 1 1 0 0 0.500000 0.000000 PAUSED";

// By value: the parsed line is a temporary at every call site.
template <typename T>
T as(const Parsed<ControllerLine>& p) {
  EXPECT_TRUE(p) << p.error;
  if (!p) return T{};
  EXPECT_TRUE(std::holds_alternative<T>(*p.value));
  return std::holds_alternative<T>(*p.value) ? std::get<T>(*p.value) : T{};
}

TEST(RobotLine, ParsesTheExampleState) {
  const auto p = parse_controller_line(kExampleState);
  const State s = as<State>(p);
  EXPECT_EQ(s.seq, 1);
  EXPECT_DOUBLE_EQ(s.time_s, 12.004);
  EXPECT_DOUBLE_EQ(s.tcp_xyz_m[0], -1.0);
  EXPECT_DOUBLE_EQ(s.tcp_xyz_m[2], 1.37078);
  EXPECT_DOUBLE_EQ(s.tcp_rpy_rad[0], 3.141593);
  ASSERT_EQ(s.joints.size(), 7u);
  EXPECT_DOUBLE_EQ(s.joints[0], -1.078275);
  EXPECT_DOUBLE_EQ(s.joints[4], -2.617994);
  EXPECT_DOUBLE_EQ(s.joints[6], 0.0);
  EXPECT_EQ(s.shoulder, 1);
  EXPECT_EQ(s.elbow, 1);
  EXPECT_EQ(s.wrist, 0);
  EXPECT_EQ(s.turns, 0);
  EXPECT_DOUBLE_EQ(s.speed_m_s, 0.5);
  EXPECT_DOUBLE_EQ(s.override, 0.0);
  EXPECT_EQ(s.motion, Motion::kPaused);
}

TEST(RobotLine, ParsesHelloAndAcks) {
  const Hello h = as<Hello>(parse_controller_line("HELLO 1 rail7 7"));
  EXPECT_EQ(h, (Hello{1, "rail7", 7}));
  const Ack ok = as<Ack>(parse_controller_line("ACK 2 OK\r"));
  EXPECT_EQ(ok, (Ack{2, true, ""}));
  // Multiple spaces anywhere; the reason text comes back single-spaced.
  const Ack err = as<Ack>(parse_controller_line("  ACK   17 ERR   bad  limit "));
  EXPECT_EQ(err, (Ack{17, false, "bad limit"}));
}

TEST(RobotLine, AcceptsEveryNumberFormOfTheGrammar) {
  EXPECT_EQ(parse_real("-0.125"), -0.125);
  EXPECT_EQ(parse_real("1e-3"), 1e-3);
  EXPECT_EQ(parse_real("2.5E+2"), 250.0);
  EXPECT_EQ(parse_real("7"), 7.0);
  EXPECT_EQ(parse_real(".5"), 0.5);
  EXPECT_EQ(parse_real("5."), 5.0);
  EXPECT_EQ(parse_integer("-42"), -42);
  EXPECT_EQ(parse_integer("9223372036854775807"), INT64_MAX);
}

TEST(RobotLine, RefusesWhatIsNotANumber) {
  for (const char* t : {"", "-", "+1", "nan", "NaN", "inf", "-inf", "infinity", "0x10", "1e", "1e+",
                        "e5", ".", "-.", "1.2.3", "1,5", "1e999", "-1e400", "١", "1f", " 1"})
    EXPECT_FALSE(parse_real(t)) << "'" << t << "'";
  for (const char* t : {"", "-", "+1", "1.0", "1e3", "9223372036854775808", "0x1", "12a"})
    EXPECT_FALSE(parse_integer(t)) << "'" << t << "'";
}

TEST(RobotLine, RoundTripsEveryLineItFormats) {
  State s;
  s.seq = 123456789012;
  s.time_s = 98765.432109;
  s.tcp_xyz_m = {0.1 + 0.2, -1e-9, 1.370780};
  s.tcp_rpy_rad = {3.141592653589793, -0.0, 1e-300};
  s.joints = {-1.078275, 1.5707963267948966, -1.0471975511965976, 2, 0, 0, 1e10};
  s.shoulder = 1;
  s.wrist = 1;
  s.turns = -3;
  s.speed_m_s = 0.5;
  s.override = 0.25;
  s.motion = Motion::kSlow;
  EXPECT_EQ(as<State>(parse_controller_line(format(s))), s);
  EXPECT_EQ(as<Hello>(parse_controller_line(format(Hello{1, "rail7", 7}))), (Hello{1, "rail7", 7}));
  EXPECT_EQ(as<Ack>(parse_controller_line(format(Ack{9, false, "bad limit"}))), (Ack{9, false, "bad limit"}));

  EXPECT_EQ(format(BridgeLine{BridgeOp::kHeartbeat, 1, 0}), "HB 1\n");
  EXPECT_EQ(format(BridgeLine{BridgeOp::kStop, 4, 0}), "STOP 4\n");
  EXPECT_EQ(format(BridgeLine{BridgeOp::kSlow, 3, 0.25}), "SLOW 3 0.25\n");
  EXPECT_EQ(format(BridgeLine{BridgeOp::kResume, 2, 0}), "RESUME 2\n");
  for (const BridgeLine& b : {BridgeLine{BridgeOp::kHeartbeat, 1, 0}, BridgeLine{BridgeOp::kSlow, 3, 0.3},
                              BridgeLine{BridgeOp::kResume, 5, 0}, BridgeLine{BridgeOp::kStop, 6, 0}}) {
    const std::string text = format(b);
    const auto p = parse_bridge_line(text);
    ASSERT_TRUE(p) << p.error;
    EXPECT_EQ(*p.value, b);
  }
}

TEST(RobotLine, RefusesBadBridgeLines) {
  for (const char* l : {"HB", "HB 1 2", "STOP x", "SLOW 3", "SLOW 3 0", "SLOW 3 -0.5", "SLOW 3 nan",
                        "RESUME 1.5", "GO 1", "hb 1", ""})
    EXPECT_FALSE(parse_bridge_line(l)) << l;
  EXPECT_EQ(parse_bridge_line("SLOW 3 0").error, "SLOW: limit '0' must be > 0");
}

// Replaces token `index` (0 = keyword) of the example line.
std::string with_token(std::size_t index, const std::string& value) {
  auto tokens = split_tokens(kExampleState);
  std::string out;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    if (i) out += ' ';
    out += i == index ? value : std::string(tokens[i]);
  }
  return out;
}

TEST(RobotLine, RefusesStateLinesWithAnyBadToken) {
  // Each case names the field in the error.
  const struct { std::size_t index; const char* value; const char* field; } cases[] = {
      {1, "1.5", "seq"},      {2, "nan", "time_s"},  {2, "1e11", "time_s"}, {3, "inf", "x"},
      {6, "abc", "roll"},     {10, "1e999", "joint"}, {17, "2", "shoulder"}, {19, "-1", "wrist"},
      {20, "1.0", "turns"},   {20, "4294967296", "turns"}, {21, "-0.1", "speed"},
      {22, "1.5", "override"}, {23, "running", "motion"}, {23, "STOPPED", "motion"},
  };
  for (const auto& c : cases) {
    const auto p = parse_controller_line(with_token(c.index, c.value));
    EXPECT_FALSE(p) << c.index << " " << c.value;
    EXPECT_NE(p.error.find(c.field), std::string::npos) << p.error;
  }
}

TEST(RobotLine, RefusesWrongTokenCounts) {
  // njoints says 7 but 6 follow (one token short), or 8 (one too many).
  const std::string line(kExampleState);
  const auto p = parse_controller_line(line.substr(0, line.rfind(' ')));
  EXPECT_FALSE(p);
  EXPECT_FALSE(parse_controller_line(line + " PAUSED"));
  EXPECT_EQ(parse_controller_line(with_token(9, "6")).error, "STATE: 24 tokens, expected 23 for njoints 6");
  EXPECT_FALSE(parse_controller_line(with_token(9, "0")));
  EXPECT_FALSE(parse_controller_line(with_token(9, "100000")));
  EXPECT_FALSE(parse_controller_line(with_token(9, "-7")));
  EXPECT_FALSE(parse_controller_line("STATE"));
  EXPECT_FALSE(parse_controller_line("HELLO 1 rail7"));
  EXPECT_FALSE(parse_controller_line("HELLO 1 rail7 7 extra"));
  EXPECT_FALSE(parse_controller_line("HELLO x rail7 7"));
  EXPECT_FALSE(parse_controller_line("ACK 3"));
  EXPECT_FALSE(parse_controller_line("ACK 3 MAYBE"));
  EXPECT_FALSE(parse_controller_line("ACK x OK"));
  EXPECT_EQ(parse_controller_line("STAT 1").error, "unknown keyword 'STAT'");
  EXPECT_EQ(parse_controller_line("   ").error, "empty line");
}

TEST(RobotLine, EnforcesTheLengthLimitAndPrintableAscii) {
  // 1023 bytes of content + '\n' is the longest allowed line.
  const std::string ack = "ACK 1 ERR ";
  const std::string fits = ack + std::string(kMaxLineBytes - 1 - ack.size(), 'x');
  EXPECT_TRUE(parse_controller_line(fits));
  EXPECT_TRUE(parse_controller_line(fits + "\n"));
  EXPECT_FALSE(parse_controller_line(fits + "\r\n")) << "the '\\r' counts towards the limit";
  EXPECT_TRUE(parse_controller_line(fits.substr(0, fits.size() - 1) + "\r\n"));
  EXPECT_FALSE(parse_controller_line(fits + "x"));
  std::string tab = kExampleState;
  tab[5] = '\t';
  EXPECT_FALSE(parse_controller_line(tab));
  EXPECT_FALSE(parse_controller_line(std::string("ACK 1 OK \0", 10)));
  EXPECT_FALSE(parse_controller_line("ACK 1 OK \xc3\xa9"));
}

TEST(RobotLine, SurvivesRandomBytesAndMutations) {
  std::mt19937 rng(1234);
  std::uniform_int_distribution<int> byte(0, 255), len(0, 1100);
  int accepted = 0;
  for (int i = 0; i < 5000; ++i) {
    std::string s(static_cast<std::size_t>(len(rng)), '\0');
    for (char& c : s) c = static_cast<char>(byte(rng));
    accepted += parse_controller_line(s) ? 1 : 0;
    accepted += parse_bridge_line(s) ? 1 : 0;
  }
  EXPECT_EQ(accepted, 0);
  // Mutations of a valid line: any single-byte change either parses to a full
  // State or is refused; it never crashes (ASan/UBSan run this).
  const std::string base(kExampleState);
  const std::string alphabet = "0123456789.-+eE ;xNa\r";
  std::uniform_int_distribution<std::size_t> pos(0, base.size() - 1), pick(0, alphabet.size() - 1);
  for (int i = 0; i < 5000; ++i) {
    std::string s = base;
    s[pos(rng)] = alphabet[pick(rng)];
    const auto p = parse_controller_line(s);
    if (p) {
      ASSERT_TRUE(std::holds_alternative<State>(*p.value));
      EXPECT_EQ(std::get<State>(*p.value).joints.size(), 7u);
    } else {
      EXPECT_FALSE(p.error.empty());
    }
  }
}

}  // namespace
}  // namespace ssm::core::robot_line
