#pragma once
// Scan odometry: the pose of a moving laser in a fixed "odometry" frame,
// estimated from its own scans, for recordings without wheel odometry. Each
// scan is matched (icp_register_2d) to a small local map, the last few
// keyframes (earlier scans held at their estimated poses), from a
// constant-velocity prediction; a new keyframe is taken once the laser has
// moved far enough from the last one. Several keyframes make a denser target
// than one scan: sparse scans (outdoors, most beams without echo) match
// better. The frame's origin is the laser's pose at the first usable scan.
//
// Robust by construction: a scan that cannot be matched (too few points, a
// fit judged bad, a correction implausibly far from the prediction) keeps
// the prediction and is counted; the pose is never NaN. Drift accumulates
// over keyframes (no loop closure): this is odometry, not a map.
//
// Pure: time is an argument, no globals, no clock.
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "ssm/core/base/geometry.hpp"
#include "ssm/core/base/time.hpp"
#include "ssm/core/cell/scan.hpp"
#include "ssm/core/tracking/pcl/icp_registration.hpp"

namespace ssm::core::inline tracking {

struct ScanOdometryParams {
  // Looser than the scanner-to-scanner calibration's: a moving base sees
  // people, vegetation and a sweep that is not de-skewed.
  IcpParams icp{.max_correspondence_m = 0.5,
                .max_iterations = 50,
                .max_rms_m = 0.06,
                .min_inlier_fraction = 0.5,
                .inlier_distance_m = 0.1};
  int min_points = 30;                    // fewer echoes: not matched
  // Echoes nearer than this are left out of the matching (0: none): a
  // person followed at a constant distance moves with the laser and would
  // pull the fit towards no motion.
  double min_range_m = 0.0;
  double keyframe_distance_m = 0.3;       // a new keyframe beyond this travel...
  double keyframe_angle_rad = 0.15;       // ...or this turn since the last one
  double max_correction_m = 0.5;          // a fit this far from the prediction is rejected
  double max_correction_rad = 0.3;
  double max_prediction_gap_s = 0.5;      // longer gaps: predict no motion
  // Weight of the newest matched motion in the velocity (1: the last motion
  // alone; less damps the jitter of fits on sparse scans).
  double velocity_gain = 0.5;
  // The velocity is multiplied by this at each scan not matched (1: the
  // constant-velocity prediction carries on; less: it fades to standing still).
  double velocity_kept_unmatched = 1.0;
  int rekey_after_rejections = 5;         // consecutive rejections: the current scan starts a new local map
  int local_map_keyframes = 5;            // keyframes matched against (the newest; 1: the last keyframe alone)
};

// What one scan gave.
struct ScanOdometryStep {
  enum class Kind {
    kFirst,        // the first usable scan: the odometry frame's origin
    kMatched,      // fit accepted
    kRejected,     // fit judged bad or too far from the prediction: prediction kept
    kTooFewPoints, // not matched: prediction kept
    kNotIncreasing // stamp not after the last one: the last pose, nothing changes
  };
  Kind kind = Kind::kFirst;
  Pose2 pose;                 // the laser's pose in the odometry frame at the stamp
  bool new_keyframe = false;
  std::string problem;        // why not matched
};

struct ScanOdometryCounts {
  std::int64_t scans = 0, matched = 0, rejected = 0, too_few_points = 0, not_increasing = 0;
  std::int64_t keyframes = 0, rekeys = 0;   // rekeys: new local maps after consecutive rejections
};

class ScanOdometry {
 public:
  explicit ScanOdometry(ScanOdometryParams params = {}) : params_(params) {}

  // points_laser: the scan's echoes in the laser's frame, measured at stamp_us.
  ScanOdometryStep add(TimeUs stamp_us, const std::vector<Point2>& points_laser);

  const ScanOdometryCounts& counts() const { return counts_; }
  Pose2 pose() const { return pose_; }
  const ScanOdometryParams& params() const { return params_; }

 private:
  Pose2 predict(TimeUs stamp_us) const;
  void set_keyframe(const std::vector<Point2>& points, const Pose2& pose);

  ScanOdometryParams params_;
  ScanOdometryCounts counts_;
  bool started_ = false, has_keyframe_ = false;
  TimeUs last_us_ = 0;
  Pose2 pose_;
  // The motion per second in the laser's frame (x, y, yaw): constant velocity.
  Pose2 velocity_per_s_;
  std::deque<std::vector<Point2>> local_map_;   // the keyframes' points, in the odometry frame
  std::vector<Point2> target_;                  // their union: the ICP target
  Pose2 keyframe_pose_;                         // the newest keyframe's
  int consecutive_rejections_ = 0;
};

// A scan's echoes (range_min..range_max of the scanner) as points in the
// laser's own frame (its bearings, not the cell's).
std::vector<Point2> scan_points_laser(const Scan& scan, const ScannerConfig& scanner);

}  // namespace ssm::core::tracking
