#include "ssm/core/tracking/human_grouping.hpp"

#include <gtest/gtest.h>

using namespace ssm::core;

TEST(HumanGrouping, PairsClosestLegsAndKeepsLoneLegs) {
  LegParams p;
  p.max_leg_separation_m = 0.6;
  p.leg_radius_m = 0.06;
  p.min_radius_m = 0.2;
  // (0,0)-(0.3,0) pair; (0.8,0) is 0.5 from (0.3,0) but that leg is taken; (2,0) alone.
  const std::vector<Leg> legs{{{0, 0}, 0.1, 5}, {{0.3, 0}, 0.1, 5}, {{0.8, 0}, 0.1, 5}, {{2, 0}, 0.1, 5}};
  const auto h = group_legs(legs, p);
  ASSERT_EQ(h.size(), 3u);
  EXPECT_EQ(h[0].leg_count, 2);
  EXPECT_NEAR(h[0].centre.x_m, 0.15, 1e-12);
  EXPECT_NEAR(h[0].radius_m, 0.15 + 0.06, 1e-12);
  EXPECT_EQ(h[1].leg_count, 1);
  EXPECT_NEAR(h[1].centre.x_m, 0.8, 1e-12);
  EXPECT_NEAR(h[1].radius_m, 0.2, 1e-12);   // min radius
  EXPECT_NEAR(h[2].centre.x_m, 2.0, 1e-12);
}

TEST(HumanGrouping, SameLegFromTwoScannersIsMerged) {
  std::vector<Leg> legs{{{1.0, 0}, 0.1, 3}, {{1.05, 0}, 0.1, 1}, {{1.5, 0}, 0.1, 2}};
  merge_duplicate_legs(legs, 0.12);
  ASSERT_EQ(legs.size(), 2u);
  EXPECT_NEAR(legs[0].centre.x_m, 1.0125, 1e-12);   // weighted by points 3:1
  EXPECT_EQ(legs[0].points, 4);
}

TEST(HumanGrouping, ClustersBecomeLegsWhenPlausible) {
  ForegroundFrame f;
  for (int i = 0; i < 5; ++i) {
    ForegroundPoint p;
    p.p = {1.0, 0.02 * i};
    p.centre_guess = {1.06, 0.02 * i};
    f.points.push_back(p);
  }
  LegParams lp;
  lp.min_points = 3;
  lp.max_width_m = 0.4;
  const auto legs = clusters_to_legs(f, {{0, 1, 2, 3, 4}, {0, 1}}, lp);
  ASSERT_EQ(legs.size(), 1u);   // the 2-point cluster is too small
  EXPECT_NEAR(legs[0].centre.x_m, 1.06, 1e-12);
  EXPECT_NEAR(legs[0].centre.y_m, 0.04, 1e-12);
  EXPECT_NEAR(legs[0].width_m, 0.08, 1e-12);
}
