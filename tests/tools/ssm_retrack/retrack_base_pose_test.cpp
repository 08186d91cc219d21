// ssm_retrack on a log with BASE_POSE (a scanner on a moving base, as
// ssm_import writes it): the poses are copied and the base's motion reported;
// NaN or out-of-order poses are refused and counted.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "retrack.hpp"
#include "retrack_test_log.hpp"
#include "ssm/base_pose_t.hpp"
#include "ssm/logger/log_reader.hpp"
#include "ssm/logger/log_writer.hpp"
#include "tracker/tracker_test_util.hpp"

namespace {

using namespace ssm;
namespace fs = std::filesystem;
using core::TimeUs;

constexpr TimeUs kT0 = 1'700'000'000'000'000;

using test::write;

ssm::base_pose_t pose(TimeUs t, double x, double y, double yaw) {
  ssm::base_pose_t p{};
  p.utime = t;
  p.frame_id = "odom";
  p.base_frame_id = "base_link";
  p.x_m = x;
  p.y_m = y;
  p.yaw_rad = yaw;
  p.sender = "odometry";
  return p;
}

TEST(RetrackBasePose, TheBasesMotionIsReportedAndBadPosesCounted) {
  const fs::path dir = test::scratch_dir("ssm_retrack_test", "base_pose");
  const auto cfg = test::nist_config();
  {
    logger::LogWriter w(dir / "in.lcm");
    // 40 frames at 25 Hz of an empty cell. The base: 1 m along +x over
    // frames 0..20 (0.05 m each), then a turn in place to +90 deg over
    // frames 20..40. Hand-derived: path 1.0 m, turn pi/2.
    for (int k = 0; k < 40; ++k) {
      const TimeUs t = kT0 + k * 40'000;
      for (const auto& s : cfg.cell.scanners)
        write(w, "SCAN_" + s.id, t + 2000, test::scan_msg(cfg.cell, s, core::SynthScene{}, t, k));
      const double x = 0.05 * std::min(k, 20);
      const double yaw = k <= 20 ? 0.0 : (std::numbers::pi / 2) * (k - 20) / 19.0;
      write(w, "BASE_POSE", t + 3000, pose(t, x, 0.0, yaw));
      if (k == 10) write(w, "BASE_POSE", t + 3001, pose(t + 1, NAN, 0.0, 0.0));   // NaN: refused
      if (k == 30) write(w, "BASE_POSE", t + 3001, pose(t - 40'000, 0.0, 0.0, 0.0));   // earlier stamp: refused
    }
  }
  tools::RetrackOptions o;
  o.config = cfg;
  o.log = dir / "in.lcm";
  o.out = dir / "out.lcm";
  o.background_frames = 10;
  const auto st = tools::run_retrack(o);
  EXPECT_EQ(st.base_poses, 40);
  EXPECT_EQ(st.base_pose_errors, 2);
  EXPECT_NEAR(st.base_path_m, 1.0, 1e-9);
  EXPECT_NEAR(st.base_turn_rad, std::numbers::pi / 2, 1e-9);
  const logger::LogReader r(o.out);
  int copied = 0;
  for (std::size_t i = 0; i < r.size(); ++i) copied += r.event(i).channel == "BASE_POSE";
  EXPECT_EQ(copied, 42);   // every BASE_POSE copied, the refused ones too

  o.out = dir / "ignored.lcm";
  o.base_pose_channel = "";
  const auto off = tools::run_retrack(o);
  EXPECT_EQ(off.base_poses, 0);
  EXPECT_EQ(off.base_pose_errors, 0);
}

}  // namespace
