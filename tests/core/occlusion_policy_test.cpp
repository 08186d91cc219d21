#include "ssm/core/occlusion_policy.hpp"

#include <gtest/gtest.h>

namespace ssm::core {

TEST(OcclusionPolicy, ClosestPoint) {
  const Polygon sq = {{2, -1}, {3, -1}, {3, 1}, {2, 1}};
  const Point2 p = closest_point(sq, {0, 0});
  EXPECT_NEAR(p.x_m, 2.0, 1e-12);
  EXPECT_NEAR(p.y_m, 0.0, 1e-12);
  const Point2 corner = closest_point(sq, {0, 3});
  EXPECT_NEAR(corner.x_m, 2.0, 1e-12);
  EXPECT_NEAR(corner.y_m, 1.0, 1e-12);
  const Point2 inside = closest_point(sq, {2.5, 0.5});
  EXPECT_EQ(inside, (Point2{2.5, 0.5}));
}

TEST(OcclusionPolicy, Overlap) {
  const Polygon a = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  EXPECT_TRUE(polygons_overlap(a, {{1, 1}, {3, 1}, {3, 3}, {1, 3}}));
  EXPECT_FALSE(polygons_overlap(a, {{3, 0}, {4, 0}, {4, 1}}));
  // A cross: no vertex inside the other, edges cross.
  EXPECT_TRUE(polygons_overlap({{-1, 0.5}, {3, 0.5}, {3, 1.5}, {-1, 1.5}}, {{0.5, -1}, {1.5, -1}, {1.5, 3}, {0.5, 3}}));
}

TEST(OcclusionPolicy, RelevantRegions) {
  MonitorConfig c;
  c.occlusion_min_area_m2 = 0.1;
  EXPECT_FALSE(region_relevant(c, {{0, 0}, {0.2, 0}, {0.2, 0.2}, {0, 0.2}}));  // 0.04 m^2
  EXPECT_TRUE(region_relevant(c, {{0, 0}, {1, 0}, {1, 1}, {0, 1}}));
  c.protected_area = {{-1, -1}, {0.5, -1}, {0.5, 0.5}, {-1, 0.5}};
  EXPECT_TRUE(region_relevant(c, {{0, 0}, {1, 0}, {1, 1}, {0, 1}}));
  EXPECT_FALSE(region_relevant(c, {{2, 2}, {3, 2}, {3, 3}, {2, 3}}));
}

TEST(OcclusionPolicy, UnseenPersonUsesStaticSpeedInEveryMode) {
  MonitorConfig c;
  c.mode = SeparationMode::kDirectional;
  c.t_r_s = 0.41;
  c.a_m_s2 = 5.0;
  c.c_h_m = 0.5;
  c.c_r_m = 0.4;
  c.k_h_static_m_s = 2.0;
  const auto h = unseen_person({{2, -1}, {3, -1}, {3, 1}, {2, 1}}, {0, 0}, 0.0);
  const auto b = pair_basis(c, h, {0, 0}, {0, 0}, 0.1, 0.0, 0.0);
  EXPECT_NEAR(b.geom.distance_m, 2.0, 1e-12);
  EXPECT_NEAR(b.k_h_m_s, 2.0, 1e-12);
  EXPECT_NEAR(pair_separation(c, b, 0.5).separation_m, 2.15, 1e-12);
}

}  // namespace ssm::core
