#pragma once
// Scanner-to-scanner registration: PCL ICP (planar, TransformationEstimation2D)
// of one scanner's background points onto another's, from an initial guess.
// A fit is judged, not trusted: it must converge, keep enough inliers and a
// small residual, otherwise `ok` is false with the reason.
#include <string>
#include <vector>

#include "ssm/core/base/geometry.hpp"

namespace ssm::core::inline tracking {

struct IcpParams {
  double max_correspondence_m = 0.3;
  int max_iterations = 100;
  double max_rms_m = 0.03;           // residual over inliers
  double min_inlier_fraction = 0.5;  // source points within inlier_distance of the target
  double inlier_distance_m = 0.05;
};

struct IcpResult {
  bool ok = false;
  std::string problem;           // why it is not ok
  Pose2 pose;                    // maps source-frame points into the target frame
  double rms_m = 0.0;            // over inliers
  double inlier_fraction = 0.0;
  bool converged = false;
};

// source: points in the source scanner's frame; target: points in the target
// frame (e.g. robot frame); initial: guess of the source scanner's pose there.
IcpResult icp_register_2d(const std::vector<Point2>& source, const std::vector<Point2>& target,
                          const Pose2& initial, const IcpParams& params);

}  // namespace ssm::core::tracking
