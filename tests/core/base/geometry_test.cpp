#include "ssm/core/base/geometry.hpp"

#include <gtest/gtest.h>

namespace ssm::core {
namespace {

TEST(Geometry, TransformRoundTrip) {
  const Pose2 pose{2.3, 0.0, deg_to_rad(180.0)};
  const Point2 local{1.0, 0.5};
  const Point2 world = transform(pose, local);
  // Facing -x from (2.3, 0): 1 m ahead is x = 1.3; 0.5 m to the scanner's left is -y.
  EXPECT_NEAR(world.x_m, 1.3, 1e-12);
  EXPECT_NEAR(world.y_m, -0.5, 1e-12);
  const Point2 back = inverse_transform(pose, world);
  EXPECT_NEAR(back.x_m, 1.0, 1e-12);
  EXPECT_NEAR(back.y_m, 0.5, 1e-12);
}

TEST(Geometry, ComposeWithInverseIsIdentity) {
  const Pose2 a{1.0, -2.0, 0.7};
  const Pose2 id = compose(a, inverse(a));
  EXPECT_NEAR(id.x_m, 0.0, 1e-12);
  EXPECT_NEAR(id.y_m, 0.0, 1e-12);
  EXPECT_NEAR(id.yaw_rad, 0.0, 1e-12);
}

TEST(Geometry, WrapAngle) {
  EXPECT_NEAR(wrap_angle(3 * std::numbers::pi / 2), -std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(wrap_angle(-3 * std::numbers::pi / 2), std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(wrap_angle(0.25), 0.25, 1e-15);
}

TEST(Geometry, PolarToPoint) {
  const Point2 p = polar_to_point({-2.3, 0.0, 0.0}, deg_to_rad(90.0), 2.0);
  EXPECT_NEAR(p.x_m, -2.3, 1e-12);
  EXPECT_NEAR(p.y_m, 2.0, 1e-12);
}

TEST(Geometry, PolygonAreaContainsAndDistance) {
  const Polygon square{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  EXPECT_DOUBLE_EQ(signed_area(square), 4.0);
  EXPECT_TRUE(contains(square, {1, 1}));
  EXPECT_FALSE(contains(square, {3, 1}));
  EXPECT_DOUBLE_EQ(distance_to_region(square, {1, 1}), 0.0);
  EXPECT_DOUBLE_EQ(distance_to_region(square, {5, 1}), 3.0);
  EXPECT_DOUBLE_EQ(distance_to_boundary(square, {1, 0.5}), 0.5);
}

TEST(Geometry, DistanceToSegment) {
  const Segment s{{0, 0}, {2, 0}};
  EXPECT_DOUBLE_EQ(distance_to_segment({1, 1}, s), 1.0);
  EXPECT_DOUBLE_EQ(distance_to_segment({3, 0}, s), 1.0);
  EXPECT_DOUBLE_EQ(distance_to_segment({-3, 4}, s), 5.0);
  EXPECT_DOUBLE_EQ(distance_to_segment({1, 1}, {{1, 0}, {1, 0}}), 1.0);
}

}  // namespace
}  // namespace ssm::core
