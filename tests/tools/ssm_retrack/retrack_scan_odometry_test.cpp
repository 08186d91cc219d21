// ssm_retrack with the ego-motion estimated from the scans (scan odometry)
// on a log without BASE_POSE: synthetic scans of the NIST cell's scanners on
// a base driving through a walled hall, at 25 Hz.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "lcm_convert.hpp"
#include "retrack.hpp"
#include "retrack_test_log.hpp"
#include "ssm/logger/log_reader.hpp"
#include "ssm/logger/log_writer.hpp"
#include "ssm/track_list_t.hpp"
#include "tracker/tracker_test_util.hpp"

namespace {

using namespace ssm;
namespace fs = std::filesystem;
using core::TimeUs;

constexpr TimeUs kT0 = 1'700'000'000'000'000;
constexpr TimeUs kDt = 40'000;

using test::write;

// The confirmed tracks of the last list at or before `until` inside the NIST
// cell's protected area (|x|, |y| <= 4.5 m): the hall's walls are foreground
// to the empty cell's background (its beams had no echo there), and the
// tracker makes tracks of pieces of them (from the first frame), far outside it.
std::vector<ssm::track_t> confirmed_at(const fs::path& file, TimeUs until) {
  std::vector<ssm::track_t> v;
  for (const auto& t : test::track_list_at(file, until).tracks)
    if (t.state != ssm::track_t::STATE_TENTATIVE && std::abs(t.x_m) <= 4.5 && std::abs(t.y_m) <= 4.5) v.push_back(t);
  return v;
}

TEST(RetrackScanOdometry, TheBasesMotionFromTheScansKeepsAStillPersonStill) {
  if (!tools::scan_odometry_available()) GTEST_SKIP() << "built without PCL";
  const fs::path dir = test::scratch_dir("ssm_retrack_test", "scan_odometry");
  const auto cfg = test::nist_config();
  // The base drives at 0.5 m/s and turns at 0.1 rad/s (0.02 m, 0.004 rad a
  // frame) in a hall of 16 x 16 m (walls outside the protected area: never
  // foreground); a person stands still at (0.5, -2.0) over the ground. No
  // BASE_POSE: the motion must come from the scans.
  const core::Point2 world{0.5, -2.0};
  const auto base = [](int k) { return core::Pose2{0.02 * k, 0.01 * k, 0.004 * k}; };
  const std::vector<core::Point2> hall{{-8, -8}, {8, -8}, {8, 8}, {-8, 8}};
  constexpr int kFrames = 65;
  {
    logger::LogWriter w(dir / "in.lcm");
    for (int k = 0; k < kFrames; ++k) {
      const TimeUs t = kT0 + k * kDt;
      core::SynthScene scene = core::cell_scene(cfg.cell);   // the cell's own objects ride on the base
      for (std::size_t i = 0; i < hall.size(); ++i)
        scene.segments.push_back({core::inverse_transform(base(k), hall[i]),
                                  core::inverse_transform(base(k), hall[(i + 1) % hall.size()])});
      core::add_person(scene, core::inverse_transform(base(k), world), 0.0);
      for (const auto& s : cfg.cell.scanners)
        write(w, "SCAN_" + s.id, t + 2000, tracker::to_scan_msg(core::synth_scan(s, scene, t), s, k));
    }
  }
  core::save_background(test::empty_background(cfg.cell), dir / "bg.yaml");
  tools::RetrackOptions o;
  o.config = cfg;
  o.log = dir / "in.lcm";
  o.out = dir / "scan.lcm";
  o.background_file = dir / "bg.yaml";
  o.scan_odometry = true;
  const auto st = tools::run_retrack(o);
  EXPECT_EQ(st.scan_odometry_scanner, cfg.cell.scanners.front().id);
  EXPECT_EQ(st.scan_odometry.scans, kFrames);
  EXPECT_EQ(st.scan_odometry.matched, kFrames - 1);
  EXPECT_EQ(st.scan_odometry.rejected, 0);
  EXPECT_EQ(st.scan_odometry.too_few_points, 0);
  // The laser turns with the base: 64 x 0.004 = 0.256 rad (the yaws add up
  // exactly; 1 deg for the fits' error, see scan_odometry_test.cpp).
  EXPECT_NEAR(st.scan_odometry_turn_rad, 0.256, core::deg_to_rad(1.0));
  // Every frame has a pose but the last scanner's of the last stamp (1 us
  // after the first scanner's, whose scans give the poses).
  EXPECT_EQ(st.frames_ego_motion + st.frames_without_base_pose, 2 * kFrames);
  EXPECT_LE(st.frames_without_base_pose, 1);
  auto tracks = confirmed_at(o.out, kT0 + 59 * kDt);
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_LT(core::distance({tracks[0].x_m, tracks[0].y_m}, core::inverse_transform(base(59), world)), 0.05);
  EXPECT_LT(std::hypot(tracks[0].vx_m_s, tracks[0].vy_m_s), 0.1);   // still over the ground

  // Without ego-motion the person moves in the cell frame at ~0.5 m/s.
  o.out = dir / "none.lcm";
  o.ego_motion = false;
  const auto off = tools::run_retrack(o);
  EXPECT_EQ(off.scan_odometry.scans, 0);
  tracks = confirmed_at(o.out, kT0 + 59 * kDt);
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_GT(std::hypot(tracks[0].vx_m_s, tracks[0].vy_m_s), 0.3);
}

}  // namespace
