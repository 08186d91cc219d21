#include "ssm/core/sim/scan_raycast.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace ssm::core {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(ScanRaycast, RayCircleHitsTheNearSide) {
  const auto t = ray_circle({0, 0}, {1, 0}, {{2, 0}, 0.5});
  ASSERT_TRUE(t.has_value());
  EXPECT_NEAR(*t, 1.5, 1e-12);
  // Off-centre by 0.3: hit at 2 - sqrt(0.25 - 0.09) = 1.6.
  const auto t2 = ray_circle({0, 0.3}, {1, 0}, {{2, 0}, 0.5});
  ASSERT_TRUE(t2.has_value());
  EXPECT_NEAR(*t2, 1.6, 1e-12);
  EXPECT_FALSE(ray_circle({0, 0.6}, {1, 0}, {{2, 0}, 0.5}).has_value());  // passes by
  EXPECT_FALSE(ray_circle({0, 0}, {-1, 0}, {{2, 0}, 0.5}).has_value());  // behind
  EXPECT_FALSE(ray_circle({2, 0}, {1, 0}, {{2, 0}, 0.5}).has_value());   // inside
}

TEST(ScanRaycast, RaySegment) {
  const Segment wall{{1, -2}, {1, 2}};
  EXPECT_NEAR(ray_segment({0, 0}, {1, 0}, wall).value_or(-1), 1.0, 1e-12);
  const double a = std::atan(0.5);
  EXPECT_NEAR(ray_segment({0, 0}, {std::cos(a), std::sin(a)}, wall).value_or(-1), std::hypot(1.0, 0.5), 1e-12);
  EXPECT_FALSE(ray_segment({0, 0}, {0, 1}, wall).has_value());
  EXPECT_FALSE(ray_segment({0, 0}, {std::cos(1.2), std::sin(1.2)}, wall).has_value());  // beyond its end
}

TEST(ScanRaycast, FanAgainstSceneWithPoseAndRangeLimit) {
  Scene scene;
  scene.segments.push_back({{1, -2}, {1, 2}});
  BeamFan fan{{0, 0, 0}, -kPi / 4, kPi / 4, 3, 10.0};
  auto r = raycast(fan, scene);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_NEAR(r[0], std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(r[1], 1.0, 1e-12);
  EXPECT_NEAR(r[2], std::sqrt(2.0), 1e-12);
  // A scanner at (3, 1) facing -x (yaw pi): beam 1 runs along -x and hits the wall at 2 m;
  // a circle in front of it at (2, 1) r 0.25 is nearer (0.75).
  scene.circles.push_back({{2, 1}, 0.25});
  fan.pose = {3, 1, kPi};
  r = raycast(fan, scene);
  EXPECT_NEAR(r[1], 0.75, 1e-9);
  // Beyond range_max: no echo.
  fan.range_max_m = 0.5;
  r = raycast(fan, scene);
  EXPECT_EQ(r[1], 0.0);
}

TEST(ScanRaycast, NoiseIsDeterministicAndHasTheRightSpread) {
  std::vector<double> a(20000, 5.0), b(20000, 5.0);
  std::mt19937_64 r1(99), r2(99);
  apply_sensor_noise(a, 0.01, 0.0, 0.05, 20.0, r1);
  apply_sensor_noise(b, 0.01, 0.0, 0.05, 20.0, r2);
  EXPECT_EQ(a, b);
  double sum = 0, sum2 = 0;
  for (double v : a) sum += v - 5.0, sum2 += (v - 5.0) * (v - 5.0);
  const double mean = sum / a.size(), sd = std::sqrt(sum2 / a.size() - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.0005);
  EXPECT_NEAR(sd, 0.01, 0.0005);
}

TEST(ScanRaycast, DropoutsAndOutOfRangeBecomeZero) {
  std::vector<double> r(10000, 3.0);
  std::mt19937_64 rng(1);
  apply_sensor_noise(r, 0.0, 0.1, 0.05, 20.0, rng);
  const auto zeros = std::count(r.begin(), r.end(), 0.0);
  EXPECT_NEAR(static_cast<double>(zeros) / r.size(), 0.1, 0.015);
  std::vector<double> s{0.0, 0.01, 30.0, 2.0};
  apply_sensor_noise(s, 0.0, 0.0, 0.05, 20.0, rng);
  EXPECT_EQ(s, (std::vector<double>{0.0, 0.0, 0.0, 2.0}));
}

}  // namespace
}  // namespace ssm::core
