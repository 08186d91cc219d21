#pragma once
// Least-squares rigid 2-D transform between matched point pairs (Umeyama /
// SVD, no scale), with the residual of every pair. Used for tracker-to-robot
// registration: tracker measurements of a tube in the gripper vs the robot's
// own TCP positions.
#include <vector>

#include "ssm/core/base/geometry.hpp"

namespace ssm::core::inline tracking {

struct RigidFit {
  Pose2 transform;                 // maps `from` points onto `to` points
  std::vector<double> residuals_m; // |T(from_i) - to_i| per pair
  double rms_m = 0.0;
  double max_m = 0.0;
};

// Throws std::invalid_argument with fewer than 3 pairs, mismatched sizes, or
// points that do not fix a rotation (all `from` points within 1 mm of each other
// or on one line... a line still fixes it; only coincident points do not).
RigidFit fit_rigid_2d(const std::vector<Point2>& from, const std::vector<Point2>& to);

}  // namespace ssm::core::tracking
