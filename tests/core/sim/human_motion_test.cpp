#include "ssm/core/sim/human_motion.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace ssm::core {
namespace {

HumanSpec pushed_mannequin() {
  HumanSpec h;
  h.id = 3;
  h.kind = HumanKind::kMannequin;
  h.leg_radius_m = 0.06;
  h.leg_spacing_m = 0.3;
  // Waits at (0, 4) until t = 2, moves to (0, 1) by t = 5 (1 m/s along -y), waits, returns.
  h.path = {{2.0, {0, 4}}, {5.0, {0, 1}}, {7.0, {0, 1}}, {10.0, {0, 4}}};
  return h;
}

TEST(HumanMotion, InterpolatesAndWaitsAtTheEnds) {
  const HumanSpec h = pushed_mannequin();
  auto s = human_state_at(h, 0.0);
  EXPECT_EQ(s.centre, (Point2{0, 4}));
  EXPECT_EQ(speed(s.velocity), 0.0);
  s = human_state_at(h, 3.5);
  EXPECT_NEAR(s.centre.y_m, 2.5, 1e-12);
  EXPECT_NEAR(s.velocity.vy_m_s, -1.0, 1e-12);
  EXPECT_NEAR(s.velocity.vx_m_s, 0.0, 1e-12);
  s = human_state_at(h, 6.0);
  EXPECT_NEAR(s.centre.y_m, 1.0, 1e-12);
  EXPECT_EQ(speed(s.velocity), 0.0);
  s = human_state_at(h, 20.0);
  EXPECT_EQ(s.centre, (Point2{0, 4}));
  EXPECT_EQ(speed(s.velocity), 0.0);
}

TEST(HumanMotion, LegsPerpendicularToHeadingAndHeadingKeptWhenStill) {
  const HumanSpec h = pushed_mannequin();
  // Walking along -y (heading -90 deg): left leg at +x, right leg at -x.
  auto s = human_state_at(h, 3.5);
  EXPECT_NEAR(s.heading_rad, -std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(s.legs[0].centre.x_m, 0.15, 1e-12);
  EXPECT_NEAR(s.legs[1].centre.x_m, -0.15, 1e-12);
  EXPECT_NEAR(s.legs[0].centre.y_m, 2.5, 1e-12);
  EXPECT_EQ(s.legs[0].radius_m, 0.06);
  // Standing at (0, 1): still faces -y.
  s = human_state_at(h, 6.0);
  EXPECT_NEAR(s.heading_rad, -std::numbers::pi / 2, 1e-12);
  // Before it first moves it already faces its first move.
  s = human_state_at(h, 0.0);
  EXPECT_NEAR(s.heading_rad, -std::numbers::pi / 2, 1e-12);
  // After walking back (+y) it faces +y: left leg at -x.
  s = human_state_at(h, 30.0);
  EXPECT_NEAR(s.heading_rad, std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(s.legs[0].centre.x_m, -0.15, 1e-12);
}

TEST(HumanMotion, NeverMovingHumanFacesPlusX) {
  HumanSpec h = pushed_mannequin();
  h.path = {{0.0, {-1, 1.5}}};
  const auto s = human_state_at(h, 3.0);
  EXPECT_EQ(s.heading_rad, 0.0);
  EXPECT_NEAR(s.legs[0].centre.y_m, 1.65, 1e-12);
  EXPECT_NEAR(s.legs[1].centre.y_m, 1.35, 1e-12);
  EXPECT_NEAR(s.legs[0].centre.x_m, -1.0, 1e-12);
}

TEST(HumanMotion, WalkerSwingsWithStrideProportionalToSpeedMannequinDoesNot) {
  HumanSpec h = pushed_mannequin();
  h.kind = HumanKind::kWalker;
  // At t = 2.25 (speed 1 m/s): swing = 0.5 * (0.5 s * 1 m/s) * sin(2 pi 2.25) = 0.25 m along -y.
  auto s = human_state_at(h, 2.25);
  const double yc = 4.0 - 0.25;
  EXPECT_NEAR(s.legs[0].centre.y_m, yc - 0.25, 1e-9);
  EXPECT_NEAR(s.legs[1].centre.y_m, yc + 0.25, 1e-9);
  // Standing walker: no swing.
  s = human_state_at(h, 6.25);
  EXPECT_NEAR(s.legs[0].centre.y_m, 1.0, 1e-12);
  // Mannequin at the same time: rigid.
  h.kind = HumanKind::kMannequin;
  s = human_state_at(h, 2.25);
  EXPECT_NEAR(s.legs[0].centre.y_m, yc, 1e-12);
  EXPECT_NEAR(s.legs[1].centre.y_m, yc, 1e-12);
}

}  // namespace
}  // namespace ssm::core
