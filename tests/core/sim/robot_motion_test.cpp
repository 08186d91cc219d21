#include "ssm/core/sim/robot_motion.hpp"

#include <gtest/gtest.h>

namespace ssm::core {
namespace {

ShuttleMotion make(double speed, double t0 = 0.0) {
  return ShuttleMotion({{-1.0, 0.0}, {1.0, 0.0}, speed}, {0.113, 5.0, 5.0}, t0);
}

TEST(RobotMotion, StartsStoppedUntilResumed) {
  auto m = make(0.5);
  m.advance_to(2.0);
  EXPECT_EQ(m.tcp(), (Point2{-1.0, 0.0}));
  EXPECT_EQ(m.speed_m_s(), 0.0);
  EXPECT_EQ(m.motion_state(), MotionState::kPaused);
  EXPECT_EQ(m.override_value(), 0.0);
}

TEST(RobotMotion, ResumeAcceleratesToProgrammedSpeed) {
  auto m = make(0.5);
  m.resume(1.0);
  // 0.5 m/s reached after 0.1 s at 5 m/s^2, having covered 0.025 m; then 0.5 m/s.
  m.advance_to(1.1);
  EXPECT_NEAR(m.speed_m_s(), 0.5, 1e-9);
  EXPECT_NEAR(m.tcp().x_m, -1.0 + 0.025, 1e-9);
  m.advance_to(2.1);
  EXPECT_NEAR(m.tcp().x_m, -1.0 + 0.025 + 0.5, 1e-9);
  EXPECT_NEAR(m.velocity().vx_m_s, 0.5, 1e-9);
  EXPECT_EQ(m.motion_state(), MotionState::kRunning);
  EXPECT_EQ(m.override_value(), 1.0);
}

struct StopCase {
  double speed, distance;  // v * 0.113 + v^2 / (2 * 5)
};

class StopDistance : public ::testing::TestWithParam<StopCase> {};

TEST_P(StopDistance, IsReactionPlusBraking) {
  const auto [v, expected] = GetParam();
  auto m = make(v);
  m.resume(0.0);
  // Reach cruise well before the stop, away from the ends: stop at x = -0.7 at most.
  const double t_stop = v / 5.0 + 0.05;
  m.advance_to(t_stop);
  ASSERT_NEAR(m.speed_m_s(), v, 1e-9);
  const double x0 = m.tcp().x_m;
  m.stop(t_stop);
  EXPECT_EQ(m.motion_state(), MotionState::kPaused);
  // Still at full speed just before the reaction time ends.
  m.advance_to(t_stop + 0.112);
  EXPECT_NEAR(m.speed_m_s(), v, 1e-9);
  m.advance_to(t_stop + 0.113 + v / 5.0 + 0.01);
  EXPECT_NEAR(m.speed_m_s(), 0.0, 1e-9);
  EXPECT_NEAR(m.tcp().x_m - x0, expected, 1e-6);
  // And it stays there.
  m.advance_to(t_stop + 5.0);
  EXPECT_NEAR(m.tcp().x_m - x0, expected, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Speeds, StopDistance,
                         ::testing::Values(StopCase{0.5, 0.0815}, StopCase{1.0, 0.213}, StopCase{2.0, 0.626}),
                         [](const auto& info) { return "v" + std::to_string(static_cast<int>(info.param.speed * 10)) + "dm_s"; });

TEST(RobotMotion, RepeatedStopKeepsTheFirstReactionTiming) {
  auto m = make(1.0);
  m.resume(0.0);
  m.advance_to(0.5);
  const double x0 = m.tcp().x_m;
  m.stop(0.5);
  m.stop(0.6);  // a second STOP inside the reaction time does not extend it
  m.advance_to(2.0);
  EXPECT_NEAR(m.tcp().x_m - x0, 0.213, 1e-6);
}

TEST(RobotMotion, SlowIsASpeedCap) {
  auto m = make(0.5);
  m.slow(0.0, 0.25);
  m.advance_to(1.0);
  EXPECT_NEAR(m.speed_m_s(), 0.25, 1e-9);
  EXPECT_DOUBLE_EQ(m.override_value(), 0.5);
  EXPECT_EQ(m.motion_state(), MotionState::kSlow);
  // A cap above the programmed speed does not change anything.
  m.slow(1.0, 2.0);
  m.advance_to(2.0);
  EXPECT_NEAR(m.speed_m_s(), 0.5, 1e-9);
  EXPECT_DOUBLE_EQ(m.override_value(), 1.0);
  EXPECT_EQ(m.motion_state(), MotionState::kRunning);
}

TEST(RobotMotion, BrakesToRestAtTheEndsAndTurnsBack) {
  auto m = make(2.0);
  m.resume(0.0);
  // 2 m line at 2 m/s with 5 m/s^2 ramps: 0.4 s ramp (0.4 m) each end, 1.2 m cruise (0.6 s).
  m.advance_to(1.4 - 1e-6);
  EXPECT_NEAR(m.tcp().x_m, 1.0, 1e-4);
  EXPECT_LT(m.speed_m_s(), 0.02);
  m.advance_to(1.45);
  EXPECT_EQ(m.direction(), -1);
  EXPECT_LT(m.velocity().vx_m_s, 0.0);
  double max_x = -1e9;
  for (double t = 1.45; t < 10.0; t += 0.01) {
    m.advance_to(t);
    max_x = std::max(max_x, m.tcp().x_m);
    EXPECT_GE(m.tcp().x_m, -1.0 - 1e-9);
    EXPECT_LE(m.speed_m_s(), 2.0 + 1e-9);
  }
  EXPECT_LE(max_x, 1.0 + 1e-9);
}

TEST(RobotMotion, ResumeAfterStopMovesAgain) {
  auto m = make(0.5);
  m.resume(0.0);
  m.stop(1.0);
  m.advance_to(2.0);
  const double x = m.tcp().x_m;
  m.resume(2.0);
  m.advance_to(3.0);
  EXPECT_GT(m.tcp().x_m, x + 0.4);
  EXPECT_NEAR(m.speed_m_s(), 0.5, 1e-9);
}

}  // namespace
}  // namespace ssm::core
