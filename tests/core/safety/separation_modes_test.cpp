#include "ssm/core/safety/separation_modes.hpp"

#include <gtest/gtest.h>

#include "safety/monitor_test_util.hpp"

namespace ssm::core {

namespace {
// The worked example's T_R, A, C_H, C_R, K_H and k_sigma in the given mode.
MonitorConfig cfg(SeparationMode mode) {
  MonitorConfig c = testing::worked_example_config();
  c.mode = mode;
  return c;
}
HumanSample human(Point2 p, Velocity2 v) {
  HumanSample h;
  h.position = p;
  h.velocity = v;
  h.radius_m = 0.2;
  return h;
}
}  // namespace

TEST(PairGeometry, ClosingSpeedAndTimeToContact) {
  // Human at (3,0) walking -x at 1 m/s, robot at origin moving +x at 0.5 m/s:
  // v = (-1.5, 0), u = (1, 0), v_c = 1.5, TTC = 3 / 1.5 = 2 s.
  const auto g = pair_geometry({3, 0}, {-1, 0}, {0, 0}, {0.5, 0});
  EXPECT_NEAR(g.distance_m, 3.0, 1e-12);
  EXPECT_NEAR(g.human_closing_m_s, 1.0, 1e-12);
  EXPECT_NEAR(g.robot_closing_m_s, 0.5, 1e-12);
  EXPECT_NEAR(g.closing_m_s, 1.5, 1e-12);
  EXPECT_NEAR(g.time_to_contact_s, 2.0, 1e-12);
  const auto away = pair_geometry({3, 0}, {1, 0}, {0, 0}, {0, 0});
  EXPECT_NEAR(away.closing_m_s, -1.0, 1e-12);
  EXPECT_EQ(away.time_to_contact_s, -1.0);
  // Sideways motion does not close the distance.
  EXPECT_NEAR(pair_geometry({0, 2}, {1, 0}, {0, 0}, {0, 0}).closing_m_s, 0.0, 1e-12);
}

TEST(SeparationModes, StaticIsTheWorkedExample) {
  const auto c = cfg(SeparationMode::kStatic);
  const auto b = pair_basis(c, human({3, 0}, {-1, 0}), {0, 0}, {0, 0}, 0.1, 0.0, 0.0);
  EXPECT_NEAR(b.k_h_m_s, 2.0, 1e-12);  // static ignores the measured 1 m/s
  const double k_r = robot_speed(c.mode, b.robot_measured_m_s, 0.5, SpeedChange::kSame);
  EXPECT_NEAR(pair_separation(c, b, k_r).separation_m, 2.15, 1e-12);
}

// Dynamic: K_H = |v_h| = 1, K_R = |v_r| = 0.5 measured:
// S = 1 * (0.41 + 0.1) + 0.205 + 0.025 + 0.9 = 1.64.
TEST(SeparationModes, DynamicUsesMeasuredSpeeds) {
  const auto c = cfg(SeparationMode::kDynamic);
  const auto b = pair_basis(c, human({3, 0}, {-1, 0}), {0, 0}, {0.5, 0}, 0.1, 0.0, 0.0);
  const double k_r = robot_speed(c.mode, b.robot_measured_m_s, 0.5, SpeedChange::kSame);
  EXPECT_NEAR(k_r, 0.5, 1e-12);
  EXPECT_NEAR(pair_separation(c, b, k_r).separation_m, 1.64, 1e-12);
}

// Velocity covariance diag 0.04 (sigma 0.2), k 2: K_H = 1 + 0.4 = 1.4,
// S = 1.4 * 0.51 + 0.205 + 0.025 + 0.9 = 1.844; the uncertainty part is 0.204.
TEST(SeparationModes, VelocityUncertaintyEnlargesKH) {
  const auto c = cfg(SeparationMode::kDynamic);
  auto h = human({3, 0}, {-1, 0});
  h.velocity_cov = Eigen::Matrix2d::Identity() * 0.04;
  const auto b = pair_basis(c, h, {0, 0}, {0.5, 0}, 0.1, 0.0, 0.0);
  EXPECT_NEAR(b.k_h_m_s, 1.4, 1e-12);
  const auto s = pair_separation(c, b, 0.5);
  EXPECT_NEAR(s.separation_m, 1.844, 1e-12);
  EXPECT_NEAR(pair_uncertainty_m(c, b, 0.5, s), 0.204, 1e-12);
}

// Position covariance diag 0.01 (sigma 0.1), k 2: C = 0.9 + 0.2; track age
// 0.1 s adds K_H * 0.1 = 0.2; robot age 0.05 s adds K_R * 0.05 = 0.025:
// S = 2.15 + 0.2 + 0.2 + 0.025 = 2.575.
TEST(SeparationModes, PositionUncertaintyAndAgeEnlargeC) {
  const auto c = cfg(SeparationMode::kStatic);
  auto h = human({3, 0}, {0, 0});
  h.position_cov << 0.01, 0.0, 0.0, 0.004;
  h.age_s = 0.1;
  const auto b = pair_basis(c, h, {0, 0}, {0, 0}, 0.1, 0.05, 0.0);
  const auto s = pair_separation(c, b, 0.5);
  EXPECT_NEAR(s.separation_m, 2.575, 1e-12);
  EXPECT_NEAR(s.intrusion_m, 0.9 + 0.2 + 0.2 + 0.025, 1e-12);
  EXPECT_NEAR(pair_uncertainty_m(c, b, 0.5, s), 0.425, 1e-12);
  // The closed-form cap at D = S gives back the speed.
  EXPECT_NEAR(*pair_max_speed(c, b, 2.575), 0.5, 1e-12);
}

TEST(SeparationModes, RadiiLargerThanConfiguredRegionsAreUsed) {
  const auto c = cfg(SeparationMode::kStatic);
  auto h = human({3, 0}, {0, 0});
  h.radius_m = 0.6;  // > C_H 0.5
  const auto b = pair_basis(c, h, {0, 0}, {0, 0}, 0.45, 0.0, 0.0);  // > C_R 0.4
  EXPECT_NEAR(b.c_nominal_m, 1.05, 1e-12);
}

// Directional, human approaching at 1 m/s, robot approaching at 0.5: S as dynamic, 1.64.
// Human receding at 1 m/s: K_H = 0 but the robot's own terms stay:
// S = 0.205 + 0.025 + 0.9 = 1.13 (netting v_c = -0.5 would have given 0.9).
TEST(SeparationModes, DirectionalSplitsClosingSpeed) {
  const auto c = cfg(SeparationMode::kDirectional);
  const auto in = pair_basis(c, human({3, 0}, {-1, 0}), {0, 0}, {0.5, 0}, 0.1, 0.0, 0.0);
  EXPECT_NEAR(pair_separation(c, in, robot_speed(c.mode, in.robot_measured_m_s, 0.5, SpeedChange::kSame))
                  .separation_m,
              1.64, 1e-12);
  const auto out = pair_basis(c, human({3, 0}, {1, 0}), {0, 0}, {0.5, 0}, 0.1, 0.0, 0.0);
  EXPECT_NEAR(out.k_h_m_s, 0.0, 1e-12);
  EXPECT_NEAR(out.geom.closing_m_s, -0.5, 1e-12);
  const double k_r = robot_speed(c.mode, out.robot_measured_m_s, 0.5, SpeedChange::kSame);
  EXPECT_NEAR(pair_separation(c, out, k_r).separation_m, 1.13, 1e-12);
  // The robot moving away from the human: K_R = 0, the human's part stays.
  const auto robot_away = pair_basis(c, human({3, 0}, {-1, 0}), {0, 0}, {-0.5, 0}, 0.1, 0.0, 0.0);
  EXPECT_NEAR(robot_away.robot_measured_m_s, 0.0, 1e-12);
  EXPECT_NEAR(pair_separation(c, robot_away, 0.0).separation_m, 0.41 + 0.9, 1e-12);
}

TEST(SeparationModes, DirectionalUncertaintyAlongTheLineOfSight) {
  auto c = cfg(SeparationMode::kDirectional);
  auto h = human({3, 0}, {0, 0});
  h.velocity_cov << 0.09, 0.0, 0.0, 1.0;  // sigma 0.3 along u = x, 1.0 across
  const auto b = pair_basis(c, h, {0, 0}, {0, 0}, 0.1, 0.0, 0.0);
  EXPECT_NEAR(b.k_h_m_s, 0.6, 1e-12);  // 0 + 2 * 0.3
  c.human_speed_floor_m_s = 0.8;
  EXPECT_NEAR(pair_basis(c, h, {0, 0}, {0, 0}, 0.1, 0.0, 0.0).k_h_m_s, 0.8, 1e-12);
}

TEST(SeparationModes, RobotSpeedNeverZeroOnRelease) {
  // A stopped robot (measured 0) resuming to 0.5: K_R = 0.5 in every mode.
  for (auto m : {SeparationMode::kStatic, SeparationMode::kDynamic, SeparationMode::kDirectional})
    EXPECT_EQ(robot_speed(m, 0.0, 0.5, SpeedChange::kRelease), 0.5);
  EXPECT_EQ(robot_speed(SeparationMode::kDynamic, 0.7, 0.5, SpeedChange::kRelease), 0.7);
  EXPECT_EQ(robot_speed(SeparationMode::kDynamic, 0.3, 0.5, SpeedChange::kSame), 0.3);
  EXPECT_EQ(robot_speed(SeparationMode::kStatic, 0.3, 0.5, SpeedChange::kSame), 0.5);
  EXPECT_EQ(robot_speed(SeparationMode::kDynamic, 0.9, 0.25, SpeedChange::kReduction), 0.25);
}

TEST(SeparationModes, MaxEigenvalue) {
  Eigen::Matrix2d m;
  m << 2.0, 1.0, 1.0, 2.0;
  EXPECT_NEAR(max_eigenvalue(m), 3.0, 1e-12);
}

}  // namespace ssm::core
