#include "ssm/core/tracking/pcl/scan_odometry.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "ssm/core/tracking/ego_motion.hpp"

namespace ssm::core::inline tracking {

namespace {
bool finite(const Pose2& p) { return std::isfinite(p.x_m) && std::isfinite(p.y_m) && std::isfinite(p.yaw_rad); }
}  // namespace

std::vector<Point2> scan_points_laser(const Scan& scan, const ScannerConfig& scanner) {
  std::vector<Point2> pts;
  pts.reserve(scan.ranges_m.size());
  for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
    const float r = scan.ranges_m[i];
    if (!is_echo(r, scanner)) continue;
    const double a = scan.angle_min_rad + static_cast<double>(i) * scan.angle_increment_rad;
    pts.push_back({r * std::cos(a), r * std::sin(a)});
  }
  return pts;
}

Pose2 ScanOdometry::predict(TimeUs stamp_us) const {
  const double dt_s = us_to_s(stamp_us - last_us_);
  if (!started_ || dt_s <= 0.0 || dt_s > params_.max_prediction_gap_s) return pose_;
  const Pose2 step{velocity_per_s_.x_m * dt_s, velocity_per_s_.y_m * dt_s, velocity_per_s_.yaw_rad * dt_s};
  return compose(pose_, step);
}

void ScanOdometry::set_keyframe(const std::vector<Point2>& points, const Pose2& pose) {
  std::vector<Point2> in_odom;
  in_odom.reserve(points.size());
  for (const auto& p : points) in_odom.push_back(transform(pose, p));
  local_map_.push_back(std::move(in_odom));
  while (static_cast<int>(local_map_.size()) > std::max(1, params_.local_map_keyframes)) local_map_.pop_front();
  target_.clear();
  for (const auto& k : local_map_) target_.insert(target_.end(), k.begin(), k.end());
  keyframe_pose_ = pose;
  has_keyframe_ = true;
  ++counts_.keyframes;
}

ScanOdometryStep ScanOdometry::add(TimeUs stamp_us, const std::vector<Point2>& points_laser) {
  ++counts_.scans;
  ScanOdometryStep step;
  if (started_ && stamp_us <= last_us_) {
    ++counts_.not_increasing;
    step.kind = ScanOdometryStep::Kind::kNotIncreasing;
    step.pose = pose_;
    step.problem = "stamp not after the last scan's";
    return step;
  }
  std::vector<Point2> near_dropped;
  const std::vector<Point2>* used = &points_laser;
  if (params_.min_range_m > 0.0) {
    for (const auto& p : points_laser)
      if (norm(p) >= params_.min_range_m) near_dropped.push_back(p);
    used = &near_dropped;
  }
  const std::vector<Point2>& points = *used;
  const Pose2 predicted = predict(stamp_us);
  const double dt_s = started_ ? us_to_s(stamp_us - last_us_) : 0.0;
  const bool enough = static_cast<int>(points.size()) >= params_.min_points;
  Pose2 estimate = predicted;

  if (!enough) {
    ++counts_.too_few_points;
    step.kind = ScanOdometryStep::Kind::kTooFewPoints;
    step.problem = "too few points (" + std::to_string(points.size()) + ", need " +
                   std::to_string(params_.min_points) + ")";
  } else if (!has_keyframe_) {
    // The first usable scan fixes the frame (the pose so far: the origin).
    step.kind = ScanOdometryStep::Kind::kFirst;
    set_keyframe(points, estimate);
    step.new_keyframe = true;
  } else {
    const IcpResult fit = icp_register_2d(points, target_, predicted, params_.icp);
    const Pose2 matched = fit.pose;
    const Pose2 correction = relative_motion(predicted, matched);
    std::ostringstream why;
    if (!fit.ok) why << fit.problem;
    else if (!finite(matched)) why << "non-finite fit";
    else if (std::hypot(correction.x_m, correction.y_m) > params_.max_correction_m ||
             std::abs(correction.yaw_rad) > params_.max_correction_rad)
      why << "fit " << std::hypot(correction.x_m, correction.y_m) << " m, " << correction.yaw_rad
          << " rad from the prediction (too far)";
    step.problem = why.str();
    if (step.problem.empty()) {
      ++counts_.matched;
      step.kind = ScanOdometryStep::Kind::kMatched;
      estimate = matched;
      consecutive_rejections_ = 0;
      // Velocity from the last pose (the prediction's base) to this one.
      if (dt_s > 0.0 && dt_s <= params_.max_prediction_gap_s) {
        const Pose2 m = relative_motion(pose_, matched);
        const double g = params_.velocity_gain;
        velocity_per_s_ = {(1 - g) * velocity_per_s_.x_m + g * m.x_m / dt_s,
                           (1 - g) * velocity_per_s_.y_m + g * m.y_m / dt_s,
                           (1 - g) * velocity_per_s_.yaw_rad + g * m.yaw_rad / dt_s};
      } else {
        velocity_per_s_ = {};
      }
      const Pose2 since_key = relative_motion(keyframe_pose_, matched);
      if (std::hypot(since_key.x_m, since_key.y_m) > params_.keyframe_distance_m ||
          std::abs(since_key.yaw_rad) > params_.keyframe_angle_rad) {
        set_keyframe(points, matched);
        step.new_keyframe = true;
      }
    } else {
      ++counts_.rejected;
      step.kind = ScanOdometryStep::Kind::kRejected;
      // A local map that no scan matches any more (the view changed while
      // the fits failed) is replaced by the current scan, at the predicted pose: a break in the
      // odometry's accuracy, not in its continuity.
      if (++consecutive_rejections_ >= params_.rekey_after_rejections) {
        local_map_.clear();   // it no longer matches: start a new one here
        set_keyframe(points, predicted);
        ++counts_.rekeys;
        step.new_keyframe = true;
        consecutive_rejections_ = 0;
      }
    }
  }
  if (started_ && step.kind != ScanOdometryStep::Kind::kMatched && step.kind != ScanOdometryStep::Kind::kFirst) {
    const double k = params_.velocity_kept_unmatched;
    velocity_per_s_ = {k * velocity_per_s_.x_m, k * velocity_per_s_.y_m, k * velocity_per_s_.yaw_rad};
  }
  if (!finite(estimate)) estimate = pose_;   // defensive: a pose is never NaN
  pose_ = estimate;
  last_us_ = stamp_us;
  started_ = true;
  step.pose = pose_;
  return step;
}

}  // namespace ssm::core::tracking
