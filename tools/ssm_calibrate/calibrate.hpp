#pragma once
// Calibration commands (docs/DESIGN.md#tracker-pipeline):
//  - scanners: where a source scanner really sits, by ICP of its background
//    echoes (its own frame) onto a target scanner's background echoes (robot
//    frame, through the target's pose in its background file), from the
//    source pose in its file (or a given guess);
//  - robot: the rigid 2-D transform tracker frame -> robot frame from >= 3
//    pairs of a tube held in the gripper, measured by the tracker and by the
//    robot, with the residual of every pair.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "ssm/core/tracking/background.hpp"
#include "ssm/core/tracking/pcl/icp_registration.hpp"
#include "ssm/core/tracking/registration.hpp"

namespace ssm::tools {

// Background echoes of one scanner: in its own frame (local) or the robot frame.
std::vector<core::Point2> background_points(const core::ScannerBackground& s, bool robot_frame);

struct ScannerCalibration {
  core::Pose2 guess;
  core::IcpResult icp;
  double moved_m = 0.0;      // |result - guess| translation
  double turned_deg = 0.0;   // |result - guess| rotation
};

// Throws std::invalid_argument when an id is not in its background.
ScannerCalibration calibrate_scanners(const core::Background& source_bg, const std::string& source_id,
                                      const core::Background& target_bg, const std::string& target_id,
                                      const std::optional<core::Pose2>& guess, const core::IcpParams& params);

struct PointPairs {
  std::vector<core::Point2> tracker, robot;
};
// CSV with header `tracker_x_m,tracker_y_m,robot_x_m,robot_y_m`; blank lines and
// lines starting with # are skipped. Throws std::runtime_error naming file:line.
PointPairs read_point_pairs(const std::filesystem::path& csv);

// Human-readable reports (what the command prints).
std::string format_scanner_calibration(const ScannerCalibration& c, const std::string& source_id,
                                       const std::string& target_id);
std::string format_rigid_fit(const core::RigidFit& fit, const PointPairs& pairs);

}  // namespace ssm::tools
