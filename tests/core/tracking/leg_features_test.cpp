#include "ssm/core/tracking/leg_features.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

using namespace ssm::core;

// Five echoes of a flat board 1 m ahead, 0.2 m wide, 5 cm apart.
// Hand values: centroid (1, 0); spread sqrt((0.01 + 0.0025 + 0 + 0.0025 + 0.01) / 5)
// = sqrt(0.005); no thickness, no bulge, every inscribed angle pi.
TEST(LegFeatures, AStraightBoardIsFlatAndItsCircleIsClipped) {
  const std::vector<Point2> pts{{1.0, -0.1}, {1.0, -0.05}, {1.0, 0.0}, {1.0, 0.05}, {1.0, 0.1}};
  const LegFeatures f = leg_features(pts, {0.0, 0.0});
  EXPECT_FLOAT_EQ(f(kPoints), 5.0f);
  EXPECT_NEAR(f(kWidth), 0.2, 1e-6);
  EXPECT_NEAR(f(kSpread), std::sqrt(0.005), 1e-6);
  EXPECT_NEAR(f(kThickness), 0.0, 1e-6);
  EXPECT_NEAR(f(kLinearity), 0.0, 1e-5);
  EXPECT_FLOAT_EQ(f(kCircleRadius), static_cast<float>(kMaxCircleRadiusM));
  EXPECT_NEAR(f(kCircleResidual), 0.0, 1e-6);
  EXPECT_NEAR(f(kBulge), 0.0, 1e-6);
  EXPECT_NEAR(f(kBoundaryLength), 0.2, 1e-6);
  EXPECT_NEAR(f(kBoundaryRegularity), 0.0, 1e-6);
  EXPECT_NEAR(f(kRange), 1.0, 1e-6);
  EXPECT_NEAR(f(kInscribedAngleMean), std::numbers::pi, 1e-5);
  EXPECT_NEAR(f(kInscribedAngleStd), 0.0, 1e-3);
}

// The front half of a leg of radius 0.1 m centred at (1, 0), seen from the
// origin: echoes every 45 deg about the centre from (1, -0.1) to (1, 0.1).
// Hand values (s = sqrt(0.5) x 0.1 = 0.0707107):
//   centroid x = (1 + (1 - s) + 0.9 + (1 - s) + 1) / 5 = 0.951716, y = 0;
//   spread^2 = (2 (0.048284^2 + 0.1^2) + 2 (0.022426^2 + s^2) + 0.051716^2) / 5 = 0.0076686;
//   bulge = (0 + s + 0.1 + s + 0) / 5 = 0.0482843 (towards the scanner);
//   each step 2 x 0.1 x sin(22.5 deg) = 0.0765367, four of them;
//   a semicircle's inscribed angle is pi/2 everywhere (Thales).
TEST(LegFeatures, ALegsFrontIsAnArcBulgingTowardsTheScanner) {
  const double s = std::sqrt(0.5) * 0.1;
  const std::vector<Point2> pts{{1.0, -0.1}, {1.0 - s, -s}, {0.9, 0.0}, {1.0 - s, s}, {1.0, 0.1}};
  const LegFeatures f = leg_features(pts, {0.0, 0.0});
  EXPECT_NEAR(f(kWidth), 0.2, 1e-6);
  EXPECT_NEAR(f(kSpread), std::sqrt(0.0076686), 1e-5);
  EXPECT_NEAR(f(kCircleRadius), 0.1, 1e-6);
  EXPECT_NEAR(f(kCircleResidual), 0.0, 1e-6);
  EXPECT_NEAR(f(kBulge), 0.0482843, 1e-6);
  EXPECT_NEAR(f(kBoundaryLength), 4 * 0.0765367, 1e-6);
  EXPECT_NEAR(f(kBoundaryRegularity), 0.0, 1e-6);
  EXPECT_NEAR(f(kRange), 0.951716, 1e-6);
  EXPECT_NEAR(f(kInscribedAngleMean), std::numbers::pi / 2, 1e-5);
  EXPECT_NEAR(f(kInscribedAngleStd), 0.0, 1e-3);
  EXPECT_GT(f(kLinearity), 0.1);
}

// The same arc seen from behind (the scanner beyond the centre): a hollow,
// not a front. Only the bulge's sign says so.
TEST(LegFeatures, TheBulgeIsSignedByTheScannersSide) {
  const double s = std::sqrt(0.5) * 0.1;
  const std::vector<Point2> pts{{1.0, -0.1}, {1.0 - s, -s}, {0.9, 0.0}, {1.0 - s, s}, {1.0, 0.1}};
  EXPECT_NEAR(leg_features(pts, {3.0, 0.0})(kBulge), -0.0482843, 1e-6);
}

TEST(LegFeatures, FewEchoesGiveTheDegenerateValues) {
  const std::vector<Point2> two{{1.0, 0.0}, {1.0, 0.03}};
  const LegFeatures f = leg_features(two, {0.0, 0.0});
  EXPECT_FLOAT_EQ(f(kPoints), 2.0f);
  EXPECT_NEAR(f(kWidth), 0.03, 1e-6);
  EXPECT_FLOAT_EQ(f(kCircleRadius), static_cast<float>(kMaxCircleRadiusM));
  EXPECT_FLOAT_EQ(f(kInscribedAngleMean), 0.0f);
  EXPECT_TRUE(f.allFinite());
  EXPECT_TRUE(leg_features(std::vector<Point2>{}, {0.0, 0.0}).allFinite());
}
