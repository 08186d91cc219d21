#pragma once
// The shape of one cluster of echoes, as the numbers a leg classifier
// (leg_classifier.hpp) decides on. Every feature is invariant to where the
// cluster is and how it is turned except the range to the scanner, which says
// how far apart the beams are there. Points in beam order, in any frame, with
// the scanner's position in the same frame.
#include <Eigen/Core>
#include <span>

#include "ssm/core/base/geometry.hpp"

namespace ssm::core::inline tracking {

inline constexpr int kLegFeatureCount = 13;
using LegFeatures = Eigen::Matrix<float, kLegFeatureCount, 1>;
static_assert(LegFeatures::RowsAtCompileTime == kLegFeatureCount);

// Named indices into LegFeatures.
enum LegFeature : int {
  kPoints = 0,          // number of echoes
  kWidth = 1,           // first to last echo (m)
  kSpread = 2,          // RMS distance of the echoes from their centroid (m)
  kThickness = 3,       // RMS distance across the best straight line (m): thickness_m
  kLinearity = 4,       // thickness / width (0: a straight edge)
  kCircleRadius = 5,    // radius of the best-fit circle (m), at most kMaxCircleRadiusM
  kCircleResidual = 6,  // RMS distance of the echoes from that circle (m)
  kBulge = 7,           // mean depth of the echoes before the first-last chord, towards the scanner (m); a leg's front is > 0
  kBoundaryLength = 8,  // sum of the distances between neighbouring echoes (m)
  kBoundaryRegularity = 9,   // standard deviation of those distances (m)
  kRange = 10,          // scanner to centroid (m)
  kInscribedAngleMean = 11,  // mean angle first-echo / echo / last-echo over the inner echoes (rad): pi for a line, ~pi/2..3pi/4 for an arc
  kInscribedAngleStd = 12,   // its standard deviation (rad): small on a circle's arc
};

inline constexpr double kMaxCircleRadiusM = 1.0;   // a line's fit is clipped here

// The features of a cluster; fewer than 3 points give the degenerate values
// (thickness, residual, bulge, angles 0; radius kMaxCircleRadiusM).
LegFeatures leg_features(std::span<const Point2> points, Point2 scanner);

}  // namespace ssm::core::tracking
