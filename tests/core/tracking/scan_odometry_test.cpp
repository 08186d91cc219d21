// Scan odometry (PCL ICP) on synthetic scans of a static room: the laser's
// path is recovered; a scan that cannot be matched keeps the prediction and
// is counted. Built only with PCL (ssm_core_pcl; SSM_HAVE_CORE_PCL).
#ifdef SSM_HAVE_CORE_PCL
#include "ssm/core/tracking/pcl/scan_odometry.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "ssm/core/sim/scan_synth.hpp"

namespace ssm::core {
namespace {

constexpr TimeUs kT0 = 1'000'000;
constexpr TimeUs kPeriodUs = 100'000;   // 10 Hz

// A room of 8 x 6 m with pillars and a partition: no symmetry ICP could slip along.
SynthScene room() {
  SynthScene s;
  const Point2 a{-3, -3}, b{5, -3}, c{5, 3}, d{-3, 3};
  s.segments = {{a, b}, {b, c}, {c, d}, {d, a}, {{1.0, 3.0}, {1.0, 1.8}}};
  s.circles = {{{2.0, 1.5}, 0.2}, {{-1.0, -2.0}, 0.15}, {{3.5, -1.8}, 0.3}, {{-2.2, 1.9}, 0.25}};
  return s;
}

ScannerConfig laser_at(const Pose2& pose) {
  ScannerConfig sc;
  sc.id = "laser";
  sc.pose = pose;   // in the room's frame: the ray caster's scene frame
  sc.fov_rad = deg_to_rad(270.0);
  sc.resolution_rad = deg_to_rad(0.5);
  sc.rate_hz = 10.0;
  sc.range_min_m = 0.05;
  sc.range_max_m = 15.0;
  return sc;
}

std::vector<Point2> points_at(const Pose2& pose, const SynthScene& scene) {
  const ScannerConfig sc = laser_at(pose);
  return scan_points_laser(synth_scan(sc, scene, 0), sc);
}

// The laser's true pose at scan k: 0.05 m forward, 0.01 m left and 0.01 rad
// of turn per scan (0.5 m/s, 0.1 rad/s), from (-1, 0, 0) in the room.
Pose2 truth(int k) { return {-1.0 + 0.05 * k, 0.01 * k, 0.01 * k}; }

TEST(ScanOdometry, RecoversAKnownPathThroughAStaticRoom) {
  const SynthScene scene = room();
  ScanOdometry odo;
  const Pose2 origin_inv = inverse(truth(0));
  // Tolerance: the ranges are exact (floats: ~1e-6 m), so the error is ICP's
  // point-to-point bias between beams that sample the walls at different
  // places: at most half the beam spacing at the farthest wall (6.5 m x
  // 0.5 deg / 2 = 2.8 cm) per fit if every point were biased alike, far
  // less as ~500 points on walls in every direction average it (~1 cm).
  // The error adds up over keyframes (one per 0.3 m or 0.15 rad: 10 over
  // this 3 m path), as a random walk: sqrt(10) x 1 cm = 3 cm; 5 cm and 1 deg
  // (1 cm at the ~4 m mean range is 0.15 deg per keyframe) bound it.
  const double kTolM = 0.05, kTolRad = deg_to_rad(1.0);
  constexpr int kScans = 60;
  for (int k = 0; k < kScans; ++k) {
    const auto step = odo.add(kT0 + k * kPeriodUs, points_at(truth(k), scene));
    const Pose2 want = compose(origin_inv, truth(k));   // the odometry frame: the first scan's laser
    EXPECT_EQ(step.kind, k == 0 ? ScanOdometryStep::Kind::kFirst : ScanOdometryStep::Kind::kMatched)
        << "scan " << k << ": " << step.problem;
    EXPECT_NEAR(step.pose.x_m, want.x_m, kTolM) << "scan " << k;
    EXPECT_NEAR(step.pose.y_m, want.y_m, kTolM) << "scan " << k;
    EXPECT_NEAR(wrap_angle(step.pose.yaw_rad - want.yaw_rad), 0.0, kTolRad) << "scan " << k;
  }
  const auto& c = odo.counts();
  EXPECT_EQ(c.scans, kScans);
  EXPECT_EQ(c.matched, kScans - 1);
  EXPECT_EQ(c.rejected, 0);
  EXPECT_EQ(c.too_few_points, 0);
  // A keyframe per 0.3 m (0.051 m per scan: every 6th scan) or 0.15 rad
  // (every 16th): about 59 / 6 = 10 after the first.
  EXPECT_GE(c.keyframes, 8);
  EXPECT_LE(c.keyframes, 13);
}

TEST(ScanOdometry, AScanWithTooFewPointsKeepsThePrediction) {
  const SynthScene scene = room();
  ScanOdometryParams p;
  p.velocity_gain = 1.0;              // the velocity: the last matched motion alone
  p.velocity_kept_unmatched = 0.5;    // halved at each scan not matched
  ScanOdometry odo(p);
  // Straight ahead at 0.05 m per 0.1 s (0.5 m/s), no turn.
  const auto at = [](int k) { return Pose2{-1.0 + 0.05 * k, 0.0, 0.0}; };
  for (int k = 0; k < 5; ++k) odo.add(kT0 + k * kPeriodUs, points_at(at(k), scene));
  // Scan 5 has 10 echoes (< min_points 30): the constant-velocity prediction,
  // 0.05 m on from scan 4's 0.20 m: x 0.25, y 0, yaw 0. Within the fits'
  // error: ~5 mm a fit here (exact ranges; the beams 1-4 cm apart at 1-5 m,
  // averaged over hundreds of points), and the prediction adds scan 4's pose to its motion
  // since scan 3 (two fits): 3 x 5 mm = 1.5 cm.
  std::vector<Point2> few = points_at(at(5), scene);
  few.resize(10);
  auto step = odo.add(kT0 + 5 * kPeriodUs, few);
  EXPECT_EQ(step.kind, ScanOdometryStep::Kind::kTooFewPoints);
  EXPECT_FALSE(step.new_keyframe);
  EXPECT_NEAR(step.pose.x_m, 0.25, 0.015);
  EXPECT_NEAR(step.pose.y_m, 0.0, 0.015);
  EXPECT_NEAR(step.pose.yaw_rad, 0.0, 0.005);
  EXPECT_EQ(odo.counts().too_few_points, 1);
  // Scan 6 too: the velocity halved to 0.25 m/s, 0.025 m on: x 0.275
  // (half the motion's error more: 4 x 5 mm = 2 cm).
  few = points_at(at(6), scene);
  few.resize(10);
  step = odo.add(kT0 + 6 * kPeriodUs, few);
  EXPECT_NEAR(step.pose.x_m, 0.275, 0.02);
  // The next full scan is matched again, at its true place.
  const auto next = odo.add(kT0 + 7 * kPeriodUs, points_at(at(7), scene));
  EXPECT_EQ(next.kind, ScanOdometryStep::Kind::kMatched) << next.problem;
  EXPECT_NEAR(next.pose.x_m, 0.35, 0.01);
  // An empty scan and a repeated stamp: counted, the pose finite and unchanged.
  const auto empty = odo.add(kT0 + 8 * kPeriodUs, {});
  EXPECT_EQ(empty.kind, ScanOdometryStep::Kind::kTooFewPoints);
  EXPECT_TRUE(std::isfinite(empty.pose.x_m) && std::isfinite(empty.pose.yaw_rad));
  const auto repeated = odo.add(kT0 + 8 * kPeriodUs, points_at(at(8), scene));
  EXPECT_EQ(repeated.kind, ScanOdometryStep::Kind::kNotIncreasing);
  EXPECT_EQ(repeated.pose, empty.pose);
  EXPECT_EQ(odo.counts().too_few_points, 3);
  EXPECT_EQ(odo.counts().not_increasing, 1);
}

TEST(ScanOdometry, NoUsableScanYetStaysAtTheOrigin) {
  ScanOdometry odo;
  const auto s = odo.add(kT0, {{1.0, 0.0}, {2.0, 0.0}});
  EXPECT_EQ(s.kind, ScanOdometryStep::Kind::kTooFewPoints);
  EXPECT_EQ(s.pose, Pose2{});
  EXPECT_EQ(odo.counts().keyframes, 0);
}

TEST(ScanOdometry, AFitFarFromThePredictionIsRejectedAndThePredictionKept) {
  const SynthScene scene = room();
  ScanOdometryParams p;
  p.rekey_after_rejections = 100;   // no new keyframe during this test
  p.max_correction_rad = 0.05;
  ScanOdometry odo(p);
  for (int k = 0; k < 3; ++k) odo.add(kT0 + k * kPeriodUs, points_at({-1.0, 0.0, 0.0}, scene));
  // The laser stands still, then a scan taken 0.1 rad turned: within ICP's
  // reach (0.4 m at 4 m < the 0.5 m correspondence distance), but 0.1 rad
  // from the prediction (no motion) > max_correction 0.05 rad: rejected, and
  // the pose stays (0, 0, 0).
  const auto s = odo.add(kT0 + 3 * kPeriodUs, points_at({-1.0, 0.0, 0.1}, scene));
  EXPECT_NE(s.problem.find("too far"), std::string::npos) << s.problem;
  EXPECT_EQ(s.kind, ScanOdometryStep::Kind::kRejected);
  EXPECT_FALSE(s.problem.empty());
  EXPECT_NEAR(s.pose.x_m, 0.0, 0.005);
  EXPECT_NEAR(s.pose.yaw_rad, 0.0, 0.002);
  EXPECT_EQ(odo.counts().rejected, 1);
}

}  // namespace
}  // namespace ssm::core
#endif  // SSM_HAVE_CORE_PCL
