// ssm_train_legs' pure parts: the segmentation of a scan into clusters, the
// labelling of clusters by positions, the undersampling of negatives.
#include "segment.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace ssm::tools::train_legs {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

// 0.02 rad between beams from angle 0: neighbours at range r are 2 r sin(0.01) ~ 0.02 r apart.
const ScanGeometry kGeometry{0.0, 0.02, 0.0625, 10.0};   // range_min exact in float

// Beams 0-2 at 1 m (0.02 m apart: cluster A); 3-4 at 2 m (about 1 m from A:
// a new cluster of 2 echoes, too few); 5 NaN; 6, 8, 9 at 1.5 m with 7 inf
// between (6 to 8 is 0.06 m apart: one cluster C of 3 echoes, 0.09 m wide);
// 10 below range_min, 11 at range_max (no echoes); 12-33 at 1 m (22 echoes,
// 2 sin(0.21) = 0.417 m wide: too wide, D); 34-36 at 3 m (0.06 m apart, 0.12 m wide: E).
std::vector<float> ranges() {
  std::vector<float> r{1.0f, 1.0f, 1.0f, 2.0f, 2.0f, kNaN, 1.5f, kInf, 1.5f, 1.5f, 0.01f, 10.0f};
  r.resize(34, 1.0f);
  r.insert(r.end(), {3.0f, 3.0f, 3.0f});
  return r;
}

TEST(Segment, EchoesAreFiniteAndStrictlyInsideTheRangeLimits) {
  EXPECT_TRUE(is_echo(kGeometry, 1.0f));
  EXPECT_FALSE(is_echo(kGeometry, kNaN));
  EXPECT_FALSE(is_echo(kGeometry, kInf));
  EXPECT_FALSE(is_echo(kGeometry, -kInf));
  EXPECT_FALSE(is_echo(kGeometry, 0.0625f));
  EXPECT_TRUE(is_echo(kGeometry, 0.063f));
  EXPECT_FALSE(is_echo(kGeometry, 0.0f));
  EXPECT_FALSE(is_echo(kGeometry, 10.0f));
}

TEST(Segment, ClustersSplitAtJumpsAndSmallOrWideOnesAreDropped) {
  const auto r = ranges();
  const auto c = segment_scan(kGeometry, r, {});   // jump 0.13 m, 3 points, 0.4 m
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0].first_beam, 0);   // A
  EXPECT_EQ(c[0].last_beam, 2);
  ASSERT_EQ(c[0].points.size(), 3u);
  EXPECT_NEAR(c[0].points[0].x_m, 1.0, 1e-12);
  EXPECT_NEAR(c[0].points[0].y_m, 0.0, 1e-12);
  EXPECT_NEAR(c[0].points[1].x_m, std::cos(0.02), 1e-7);
  EXPECT_NEAR(c[0].points[1].y_m, std::sin(0.02), 1e-7);
  EXPECT_EQ(c[1].first_beam, 6);   // C, across the inf beam 7
  EXPECT_EQ(c[1].last_beam, 9);
  ASSERT_EQ(c[1].points.size(), 3u);
  EXPECT_NEAR(c[1].points[1].x_m, 1.5 * std::cos(0.16), 1e-6);
  EXPECT_EQ(c[2].first_beam, 34);  // E
  EXPECT_EQ(c[2].last_beam, 36);
  // The centroid: the mean of the echoes, here of beams at 0, 0.02, 0.04 rad.
  const double cx = (1.0 + std::cos(0.02) + std::cos(0.04)) / 3, cy = (std::sin(0.02) + std::sin(0.04)) / 3;
  EXPECT_NEAR(c[0].centroid().x_m, cx, 1e-7);
  EXPECT_NEAR(c[0].centroid().y_m, cy, 1e-7);
}

TEST(Segment, TheParametersMoveTheSplitsAndTheDrops) {
  const auto r = ranges();
  // Jumps of 0.06 m now split C and E into clusters of 1 and 2 echoes; D (0.417 m) fits 0.5 m.
  SegmentParams p;
  p.jump_m = 0.05;
  p.max_width_m = 0.5;
  const auto c = segment_scan(kGeometry, r, p);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].first_beam, 0);
  EXPECT_EQ(c[1].first_beam, 12);
  EXPECT_EQ(c[1].last_beam, 33);
  EXPECT_EQ(c[1].points.size(), 22u);
  // Two echoes are enough with min_points 2: B (beams 3-4) appears.
  SegmentParams two;
  two.min_points = 2;
  const auto d = segment_scan(kGeometry, r, two);
  ASSERT_EQ(d.size(), 4u);
  EXPECT_EQ(d[1].first_beam, 3);
  EXPECT_EQ(d[1].last_beam, 4);
}

TEST(Segment, NothingFromAnEmptyOrEchoLessScan) {
  EXPECT_TRUE(segment_scan(kGeometry, {}, {}).empty());
  const std::vector<float> none{kNaN, kInf, 0.0f, 10.0f, 20.0f};
  EXPECT_TRUE(segment_scan(kGeometry, none, {}).empty());
}

TEST(Labels, ClustersWithAPositionWithinTheMatchDistanceAreLegs) {
  const auto r = ranges();
  const auto c = segment_scan(kGeometry, r, {});
  ASSERT_EQ(c.size(), 3u);
  const auto a = c[0].centroid(), cc = c[1].centroid(), e = c[2].centroid();
  const std::vector<core::Point2> positions{
      {a.x_m + 0.03, a.y_m + 0.04},   // 0.05 m from A: a match (the limit counts)
      {cc.x_m, cc.y_m + 0.06},        // 0.06 m from C: none
      {e.x_m + 0.01, e.y_m},          // two near E: E once
      {e.x_m - 0.01, e.y_m},
  };
  EXPECT_EQ(clusters_near(c, positions, 0.05 + 1e-9), (std::vector<std::size_t>{0, 2}));
  EXPECT_EQ(clusters_near(c, positions, 0.07), (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_TRUE(clusters_near(c, {}, 0.05).empty());
}

TEST(Labels, EveryNthNegativeIsKeptStartingWithTheFirst) {
  Undersampler u(3);
  std::vector<bool> kept;
  for (int i = 0; i < 7; ++i) kept.push_back(u.keep());
  EXPECT_EQ(kept, (std::vector<bool>{true, false, false, true, false, false, true}));
  Undersampler all(1);
  EXPECT_TRUE(all.keep());
  EXPECT_TRUE(all.keep());
}

}  // namespace
}  // namespace ssm::tools::train_legs
