#include "ssm/core/safety/separation.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ssm::core {

// docs/DESIGN.md#protective-separation-distance worked example: K_H 2.0, K_R 0.5, T_R 0.41, A 5.0, C 0.9 -> S 2.15 m.
// By hand: T_B = 0.5/5 = 0.1 s, K_H (T_R+T_B) = 2*0.51 = 1.02, K_R T_R = 0.205,
// B = 0.25/10 = 0.025, C = 0.9: S = 2.15.
TEST(Separation, WorkedExample) {
  const auto s = separation_distance(2.0, 0.5, 0.41, 5.0, 0.9);
  EXPECT_NEAR(s.t_b_s, 0.1, 1e-12);
  EXPECT_NEAR(s.human_term_m, 1.02, 1e-12);
  EXPECT_NEAR(s.robot_term_m, 0.205, 1e-12);
  EXPECT_NEAR(s.braking_m, 0.025, 1e-12);
  EXPECT_NEAR(s.intrusion_m, 0.9, 1e-12);
  EXPECT_NEAR(s.separation_m, 2.15, 1e-12);
}

TEST(Separation, StoppedRobotKeepsHumanTermAndC) {
  const auto s = separation_distance(2.0, 0.0, 0.41, 5.0, 0.9);
  EXPECT_NEAR(s.separation_m, 0.82 + 0.9, 1e-12);
  EXPECT_EQ(s.braking_m, 0.0);
}

// Closed-form cap for D = 2.0 at K_H 2, T_R 0.41, A 5, C 0.9: the positive root of
// K^2/10 + 0.81 K - 0.28 = 0, K = -4.05 + sqrt(4.05^2 + 2.8) = 0.332070...
TEST(Separation, MaxRobotSpeedIsTheRootOfTheQuadratic) {
  const auto k = max_robot_speed(2.0, 0.41, 5.0, 0.9, 2.0);
  ASSERT_TRUE(k);
  EXPECT_NEAR(*k, -4.05 + std::sqrt(4.05 * 4.05 + 2.8), 1e-12);
  EXPECT_NEAR(separation_distance(2.0, *k, 0.41, 5.0, 0.9).separation_m, 2.0, 1e-12);
  // The worked example inverted: budget 2.15 gives back K_R = 0.5.
  EXPECT_NEAR(*max_robot_speed(2.0, 0.41, 5.0, 0.9, 2.15), 0.5, 1e-12);
}

TEST(Separation, MaxRobotSpeedWithRobotAge) {
  // Extra K_R * age in C: S(0.5) = 2.15 + 0.5 * 0.1 = 2.2.
  EXPECT_NEAR(*max_robot_speed(2.0, 0.41, 5.0, 0.9, 2.2, 0.1), 0.5, 1e-12);
}

TEST(Separation, NoSpeedFitsWhenHumanTermAloneExceedsBudget) {
  EXPECT_FALSE(max_robot_speed(2.0, 0.41, 5.0, 0.9, 1.7));  // K_H T_R + C = 1.72
  EXPECT_NEAR(*max_robot_speed(2.0, 0.41, 5.0, 0.9, 1.72), 0.0, 1e-12);
}

}  // namespace ssm::core
