#include "ssm/core/tracking/human_grouping.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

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

TEST(HumanGrouping, ThicknessIsTheSpreadAcrossTheBestLine) {
  // On one line: 0. The corners of a unit square: every axis is a principal
  // one, variance 0.25 across each: 0.5 m. Two points fix a line: 0.
  EXPECT_NEAR(thickness_m({{0, 0}, {0.1, 0.1}, {0.3, 0.3}, {0.4, 0.4}}), 0.0, 1e-9);
  EXPECT_NEAR(thickness_m({{0, 0}, {1, 0}, {0, 1}, {1, 1}}), 0.5, 1e-12);
  EXPECT_EQ(thickness_m({{0, 0}, {1, 1}}), 0.0);
}

TEST(HumanGrouping, AStraightEdgeIsNoLegWhenTheShapeTestIsOn) {
  // A 0.2 m straight edge (11 echoes along y at x = 2) and the front of a
  // 6 cm leg at (2.06, 1) seen from the origin side: 9 echoes at 120..240 deg
  // in 15 deg steps. The leg's chord (width) is 2 x 0.06 x sin 60 = 0.1039 m;
  // across it (along x) its echoes spread 0.06 x 0.1824 = 0.0109 m RMS (the
  // cosines' spread worked by hand), ratio 0.105.
  ForegroundFrame f;
  const auto add = [&](Point2 p) {
    ForegroundPoint fp;
    fp.p = fp.centre_guess = p;
    f.points.push_back(fp);
  };
  Clusters clusters(2);
  for (int i = 0; i <= 10; ++i) {
    add({2.0, -0.1 + 0.02 * i});
    clusters[0].push_back(static_cast<int>(f.points.size()) - 1);
  }
  for (int k = 0; k < 9; ++k) {
    const double a = (120.0 + 15.0 * k) * M_PI / 180.0;
    add({2.06 + 0.06 * std::cos(a), 1.0 + 0.06 * std::sin(a)});
    clusters[1].push_back(static_cast<int>(f.points.size()) - 1);
  }
  std::vector<Point2> arc;
  for (int idx : clusters[1]) arc.push_back(f.points[idx].p);
  EXPECT_NEAR(thickness_m(arc), 0.0109, 0.0002);
  LegParams lp;
  EXPECT_EQ(clusters_to_legs(f, clusters, lp).size(), 2u);   // off by default: both
  lp.min_thickness_ratio = 0.1;
  const auto legs = clusters_to_legs(f, clusters, lp);
  ASSERT_EQ(legs.size(), 1u);
  EXPECT_NEAR(legs[0].centre.y_m, 1.0, 0.01);
  lp.min_thickness_ratio = 0.11;   // stricter than the leg's 0.105: it goes too
  EXPECT_TRUE(clusters_to_legs(f, clusters, lp).empty());
}
