#include "ssm/core/safety/occlusion_policy.hpp"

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

TEST(OcclusionPolicy, Convexity) {
  EXPECT_TRUE(is_convex({{0, 0}, {2, 0}, {2, 2}, {0, 2}}));
  EXPECT_TRUE(is_convex({{0, 2}, {2, 2}, {2, 0}, {0, 0}}));            // clockwise
  EXPECT_TRUE(is_convex({{0, 0}, {1, 0}, {2, 0}, {2, 2}, {0, 2}}));    // collinear vertex
  EXPECT_FALSE(is_convex({{0, 0}, {2, 0}, {1, 0.5}, {2, 2}, {0, 2}}));  // a dent
  EXPECT_FALSE(is_convex({{0, 0}, {1, 1}}));
}

TEST(OcclusionPolicy, ClipToConvex) {
  const Polygon area = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  // A 2 x 1 rectangle half outside: the part inside is the 1 x 1 square.
  const Polygon part = clip_to_convex({{1, 0.5}, {3, 0.5}, {3, 1.5}, {1, 1.5}}, area);
  EXPECT_NEAR(signed_area(part), 1.0, 1e-12);
  for (const auto& v : part) EXPECT_LE(v.x_m, 2.0 + 1e-12);
  // Entirely outside: nothing; entirely inside: itself; clockwise input works.
  EXPECT_TRUE(clip_to_convex({{3, 0}, {4, 0}, {4, 1}}, area).empty());
  EXPECT_NEAR(signed_area(clip_to_convex({{0.5, 0.5}, {0.5, 1}, {1, 1}}, area)), 0.125, 1e-12);
  // A non-convex L, [1,3]x[1,2] u [1,2]x[0,3] (area 4), over the area's edge:
  // inside is [1,2]x[0,2], 2 m^2.
  const Polygon l = {{1, 0}, {2, 0}, {2, 1}, {3, 1}, {3, 2}, {2, 2}, {2, 3}, {1, 3}};
  EXPECT_NEAR(std::abs(signed_area(l)), 4.0, 1e-12);
  EXPECT_NEAR(signed_area(clip_to_convex(l, area)), 2.0, 1e-12);
}

TEST(OcclusionPolicy, RelevantPartIsClippedToTheProtectedArea) {
  MonitorConfig c;
  c.occlusion_min_area_m2 = 0.1;
  EXPECT_FALSE(relevant_part(c, {{0, 0}, {0.2, 0}, {0.2, 0.2}, {0, 0.2}}));  // 0.04 m^2
  ASSERT_TRUE(relevant_part(c, {{0, 0}, {1, 0}, {1, 1}, {0, 1}}));             // no area: all of it
  c.protected_area = {{-1, -1}, {0.5, -1}, {0.5, 0.5}, {-1, 0.5}};
  // The unit square overlaps the area in [0,0.5]^2 = 0.25 m^2: that part counts.
  const auto part = relevant_part(c, {{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  ASSERT_TRUE(part);
  EXPECT_NEAR(signed_area(*part), 0.25, 1e-12);
  // The unseen person stands on the clipped part: from (0.5, 0.9) that is (0.5, 0.5),
  // not (0.5, 0.9) on the whole square.
  EXPECT_NEAR(distance(closest_point(*part, {0.5, 0.9}), {0.5, 0.5}), 0.0, 1e-12);
  // A big region that only grazes the area (0.05 x 1 inside) is below min_area.
  EXPECT_FALSE(relevant_part(c, {{0.45, -1}, {3, -1}, {3, 3}, {0.45, 3}}));
  EXPECT_FALSE(relevant_part(c, {{2, 2}, {3, 2}, {3, 3}, {2, 3}}));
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
