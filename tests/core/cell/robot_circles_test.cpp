#include "ssm/core/cell/robot_circles.hpp"

#include <gtest/gtest.h>

namespace ssm::core {
namespace {

const char* kRail7 = SSM_SOURCE_DIR "/config/robots/rail7.yaml";

// Hand-derived from the rail7 DH chain at home (see rail7.yaml): frame 2 (the
// waist) hangs at (q, -0.10915, 2.310841); the upper arm (a = -0.425) points
// along 0.5x + 0.866z, so the elbow is 0.2125 behind the carriage; the forearm
// (a = -0.39225) comes back 0.196125 forward to the wrist at q - 0.016375, and
// the forearm point (0.196 along x4 = -0.5x + 0.866z) sits 0.098 behind that;
// wrist2's d = 0.09465 along +x puts the TCP 0.078275 ahead of the carriage,
// on y = 0 (wrist1's d = 0.10915 cancels the carriage offset).
struct Expected {
  const char* name;
  double dx, y, r;
};
constexpr Expected kHome[] = {
    {"tool", 0.078275, 0.0, 0.10},
    {"forearm", -0.114375, -0.10915, 0.08},
    {"elbow", -0.2125, -0.10915, 0.10},
    {"base", 0.0, -0.10915, 0.20},
};

TEST(RobotCircles, Rail7AtHomeMatchesTheHandDerivedPositions) {
  const RobotModel m = load_robot_model(kRail7);
  for (double rail : {0.0, 1.25, -2.0}) {
    Eigen::VectorXd q = m.home;
    q[0] = rail;
    const auto circles = robot_circle_positions(m, q);
    ASSERT_EQ(circles.size(), 4u);
    for (std::size_t i = 0; i < 4; ++i) {
      EXPECT_EQ(circles[i].name, kHome[i].name);
      EXPECT_NEAR(circles[i].centre.x_m, rail + kHome[i].dx, 1e-5) << kHome[i].name;
      EXPECT_NEAR(circles[i].centre.y_m, kHome[i].y, 1e-9) << kHome[i].name;
      EXPECT_DOUBLE_EQ(circles[i].radius_m, kHome[i].r);
      EXPECT_EQ(circles[i].velocity, (Velocity2{}));
    }
  }
}

TEST(RobotCircles, RailMotionGivesEveryCircleTheRailSpeed) {
  const RobotModel m = load_robot_model(kRail7);
  RobotCircleTracker tracker(m, {0.02, 0.5});
  Eigen::VectorXd q = m.home;
  std::vector<RobotCircle> c;
  for (int k = 0; k < 20; ++k) {
    q[0] = -1.0 + 0.5 * 0.008 * k;  // 0.5 m/s along the rail, 8 ms cycle
    c = tracker.update(100.0 + 0.008 * k, q);
    if (k == 0) {
      for (const auto& circle : c) EXPECT_EQ(circle.velocity, (Velocity2{}));
    }
  }
  for (const auto& circle : c) {
    EXPECT_NEAR(circle.velocity.vx_m_s, 0.5, 1e-9) << circle.name;
    EXPECT_NEAR(circle.velocity.vy_m_s, 0.0, 1e-9) << circle.name;
  }
  EXPECT_NEAR(c[0].centre.x_m, -1.0 + 0.5 * 0.008 * 19 + 0.078275, 1e-5);
  tracker.reset();
  c = tracker.update(200.0, q);
  EXPECT_EQ(c[0].velocity, (Velocity2{}));
}

TEST(RobotCircles, ArmMotionVelocityMatchesTheJacobian) {
  // Independent check: differences of positions against J(q) qdot.
  const RobotModel m = load_robot_model(kRail7);
  RobotCircleTracker tracker(m, {0.0, 0.5});
  Eigen::VectorXd qdot(7);
  qdot << 0.2, 0.5, -0.3, 0.4, 0.1, -0.2, 0.3;
  const double dt = 1e-5;
  tracker.update(0.0, m.home);
  const auto c = tracker.update(dt, m.home + dt * qdot);
  const Eigen::VectorXd q_mid = m.home + 0.5 * dt * qdot;
  for (std::size_t i = 0; i < m.points.size(); ++i) {
    const Eigen::Vector3d v = translational_jacobian(m, q_mid, m.points[i]) * qdot;
    EXPECT_NEAR(c[i].velocity.vx_m_s, v.x(), 1e-6) << c[i].name;
    EXPECT_NEAR(c[i].velocity.vy_m_s, v.y(), 1e-6) << c[i].name;
  }
}

}  // namespace
}  // namespace ssm::core
