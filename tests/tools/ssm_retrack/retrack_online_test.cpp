// ssm_retrack with ego-motion (BASE_POSE compensated) and with
// `--background online` (the static map learned while tracking), on logs of
// synthetic scans of the NIST cell at 25 Hz.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "retrack.hpp"
#include "retrack_test_log.hpp"
#include "ssm/base_pose_t.hpp"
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

ssm::base_pose_t pose_msg(TimeUs t, const core::Pose2& p) {
  ssm::base_pose_t m{};
  m.utime = t;
  m.frame_id = "odom";
  m.base_frame_id = "base_link";
  m.x_m = p.x_m;
  m.y_m = p.y_m;
  m.yaw_rad = p.yaw_rad;
  m.sender = "odometry";
  return m;
}

ssm::track_list_t last_list(const fs::path& file) { return test::track_list_at(file, INT64_MAX); }

std::vector<const ssm::track_t*> confirmed(const ssm::track_list_t& l) {
  std::vector<const ssm::track_t*> v;
  for (const auto& t : l.tracks)
    if (t.state != ssm::track_t::STATE_TENTATIVE) v.push_back(&t);
  return v;
}

TEST(RetrackEgoMotion, BasePosesAreCompensatedAndAStillPersonStaysStillOverTheGround) {
  const fs::path dir = test::scratch_dir("ssm_retrack_test", "ego_motion");
  const auto cfg = test::nist_config();
  // The base drives at 0.5 m/s and turns at 0.1 rad/s (0.02 m, 0.004 rad a
  // frame); a person stands still at (0.5, -2.0) over the ground, so in the
  // cell frame (the base's) they move by the base's motion. BASE_POSE for
  // frames 0..59 only; frames 60..64 come after the last pose.
  const core::Point2 world{0.5, -2.0};
  const auto base = [](int k) { return core::Pose2{0.02 * k, 0.01 * k, 0.004 * k}; };
  {
    logger::LogWriter w(dir / "in.lcm");
    for (int k = 0; k < 65; ++k) {
      const TimeUs t = kT0 + k * kDt;
      const auto people = test::one_person(core::inverse_transform(base(k), world));
      for (const auto& s : cfg.cell.scanners) write(w, "SCAN_" + s.id, t + 2000, test::scan_msg(cfg.cell, s, people, t, k));
      if (k < 60) write(w, "BASE_POSE", t + 3000, pose_msg(t, base(k)));
    }
  }
  core::save_background(test::empty_background(cfg.cell), dir / "bg.yaml");
  tools::RetrackOptions o;
  o.config = cfg;
  o.log = dir / "in.lcm";
  o.out = dir / "ego.lcm";
  o.background_file = dir / "bg.yaml";
  const auto st = tools::run_retrack(o);
  // 65 frames a scanner (two scans of one stamp: the second frame 1 us
  // later, still inside the poses up to frame 59); the poses end at frame 59.
  EXPECT_EQ(st.frames_ego_motion, 2 * 60 - 1);   // frame 59's second scan is 1 us after the last pose
  EXPECT_EQ(st.frames_without_base_pose, 2 * 5 + 1);
  // At frame 59 (the last list with a pose before the uncompensated tail, 0.2 s
  // of coasting-free tracking): read the list of frame 59 instead of the last.
  const logger::LogReader r(o.out);
  ssm::track_list_t at59{};
  for (std::size_t i = 0; i < r.size(); ++i) {
    const auto e = r.event(i);
    if (e.channel != "TRACKS") continue;
    ssm::track_list_t m;
    m.decode(e.data, 0, static_cast<int>(e.size));
    if (m.utime <= kT0 + 59 * kDt) at59 = m;
  }
  auto tracks = confirmed(at59);
  ASSERT_EQ(tracks.size(), 1u);
  const core::Point2 expected = core::inverse_transform(base(59), world);
  EXPECT_LT(core::distance({tracks[0]->x_m, tracks[0]->y_m}, expected), 0.05);
  EXPECT_LT(std::hypot(tracks[0]->vx_m_s, tracks[0]->vy_m_s), 0.1);   // still over the ground

  // The same log with --no-ego-motion: the person moves in the cell frame
  // (0.5 m/s of driving plus the turn's 0.1 rad/s x ~2.3 m): the track's velocity shows it.
  o.out = dir / "no_ego.lcm";
  o.ego_motion = false;
  const auto off = tools::run_retrack(o);
  EXPECT_EQ(off.frames_ego_motion, 0);
  EXPECT_EQ(off.frames_without_base_pose, 0);
  ssm::track_list_t last = last_list(o.out);
  tracks = confirmed(last);
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_GT(std::hypot(tracks[0]->vx_m_s, tracks[0]->vy_m_s), 0.3);
}

TEST(RetrackOnline, TheStaticMapRemovesTheCellsPostsAndKeepsTheWalker) {
  const fs::path dir = test::scratch_dir("ssm_retrack_test", "online");
  const auto cfg = test::nist_config();
  ASSERT_TRUE(cfg.static_map_configured);   // config/tracker/nist.yaml's static_map section
  {
    // A person walking along +x at 1 m/s from (-3, -2) for 2 s; the cell's
    // columns and conveyor legs stand inside the protected area.
    logger::LogWriter w(dir / "in.lcm");
    for (int k = 0; k < 50; ++k) {
      const TimeUs t = kT0 + k * kDt;
      const auto people = test::one_person({-3.0 + 0.04 * k, -2.0});
      for (const auto& s : cfg.cell.scanners) write(w, "SCAN_" + s.id, t + 2000, test::scan_msg(cfg.cell, s, people, t, k));
    }
  }
  tools::RetrackOptions o;
  o.config = cfg;
  o.log = dir / "in.lcm";
  o.out = dir / "none.lcm";
  o.background_file = core::kNoBackground;
  tools::run_retrack(o);
  // With `none` the columns and the conveyor's legs are tracks too.
  EXPECT_GE(confirmed(last_list(o.out)).size(), 2u);

  o.out = dir / "online.lcm";
  o.background_file = core::kOnlineBackground;
  const auto st = tools::run_retrack(o);
  EXPECT_EQ(st.background_source.rfind("online", 0), 0u) << st.background_source;
  EXPECT_GT(st.static_points, 0);
  const ssm::track_list_t last = last_list(o.out);
  const auto tracks = confirmed(last);
  ASSERT_EQ(tracks.size(), 1u);   // the walker alone (the posts' tracks ended: static from 0.5 s, deleted 1 s later)
  EXPECT_LT(core::distance({tracks[0]->x_m, tracks[0]->y_m}, {-3.0 + 0.04 * 49, -2.0}), 0.15);

  // Without the static_map section `online` is refused, naming it.
  auto bare = cfg;
  bare.static_map_configured = false;
  o.config = bare;
  o.out = dir / "refused.lcm";
  try {
    tools::run_retrack(o);
    FAIL() << "expected a ConfigError";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("static_map"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(o.out));
}

}  // namespace
