// Offline re-tracking and track_compare on a synthetic log: an empty cell for
// the first frames (background from the log), then a person walking at a
// known constant velocity, ground truth at 100 Hz, stale TRACKS to replace.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "retrack.hpp"
#include "retrack_test_log.hpp"
#include "ssm/ground_truth_t.hpp"
#include "ssm/logger/log_reader.hpp"
#include "ssm/logger/log_writer.hpp"
#include "track_compare.hpp"
#include "tracker/tracker_test_util.hpp"

namespace {

using namespace ssm;
namespace fs = std::filesystem;
using core::TimeUs;

constexpr TimeUs kT0 = 1'700'000'000'000'000;

fs::path scratch(const std::string& name) { return test::scratch_dir("ssm_retrack_test", name); }

using test::write;

// Person from (-1.5, 2) walking +x at 0.5 m/s from t = 0.6 s; log 4 s long.
core::Point2 person_at(double t_s) { return {-1.5 + 0.5 * (t_s - 0.6), 2.0}; }

void write_log(const fs::path& file, const tracker::TrackerConfig& cfg) {
  logger::LogWriter w(file);
  for (int k = 0; k < 400; ++k) {   // 10 ms ticks
    const TimeUs t = kT0 + k * 10'000;
    const double ts = k * 0.01;
    ssm::ground_truth_t g{};
    g.utime = t;
    if (ts >= 0.6) {
      ssm::ground_truth_human_t h{};
      h.id = 1;
      h.x_m = person_at(ts).x_m;
      h.y_m = person_at(ts).y_m;
      h.vx_m_s = 0.5;
      g.humans.push_back(h);
    }
    g.nhumans = static_cast<int32_t>(g.humans.size());
    g.min_distance_m = -1;
    g.contact_human_id = -1;
    write(w, "GROUND_TRUTH", t, g);
    if (k % 4 == 0) {   // 25 Hz scans, arriving 2 ms after measurement
      core::SynthScene people;
      if (ts >= 0.6) core::add_person(people, person_at(ts), 0.0);
      for (const auto& s : cfg.cell.scanners)
        write(w, "SCAN_" + s.id, t + 2000, test::scan_msg(cfg.cell, s, people, t, k / 4));
      ssm::track_list_t old{};
      old.utime = t;
      old.tracker_name = "stale";
      write(w, "TRACKS", t + 3000, old);
    }
  }
}

tools::RetrackOptions options(const fs::path& dir, const std::string& impl, const std::string& out) {
  tools::RetrackOptions o;
  o.config = test::nist_config();
  o.log = dir / "in.lcm";
  o.out = dir / out;
  o.impl = impl;
  o.background_frames = 10;   // 0.0 .. 0.36 s: the cell is empty then
  return o;
}

std::vector<ssm::track_list_t> lists_on(const fs::path& file, const std::string& channel) {
  const logger::LogReader r(file);
  std::vector<ssm::track_list_t> v;
  for (std::size_t i = 0; i < r.size(); ++i) {
    const auto e = r.event(i);
    if (e.channel != channel) continue;
    ssm::track_list_t m;
    EXPECT_GE(m.decode(e.data, 0, static_cast<int>(e.size)), 0);
    v.push_back(m);
  }
  return v;
}

TEST(Retrack, CopiesInputsReplacesTracksAndIsDeterministic) {
  const fs::path dir = scratch("det");
  const auto cfg = test::nist_config();
  write_log(dir / "in.lcm", cfg);
  const auto a = tools::run_retrack(options(dir, "legs", "a.lcm"));
  const auto b = tools::run_retrack(options(dir, "legs", "b.lcm"));
  EXPECT_EQ(a.events_in, 400 + 100 * 3);
  EXPECT_EQ(a.events_replaced, 100);          // the stale TRACKS
  EXPECT_EQ(a.events_copied, 400 + 200);
  EXPECT_EQ(a.scans, 200);
  EXPECT_EQ(a.track_lists, 200);              // one per scan
  // The first three lists only: a scanner is held in the other's frames once
  // its period is known, from its second scan.
  EXPECT_EQ(a.degraded, 3);
  EXPECT_EQ(a.faults, 0);
  EXPECT_EQ(a.occlusion_maps, 200);
  EXPECT_NE(a.background_source.find("first 10 scans"), std::string::npos) << a.background_source;
  EXPECT_GT(a.speed_x, 1.0);

  const auto la = lists_on(dir / "a.lcm", "TRACKS"), lb = lists_on(dir / "b.lcm", "TRACKS");
  ASSERT_EQ(la.size(), 200u);
  ASSERT_EQ(la.size(), lb.size());
  for (std::size_t i = 0; i < la.size(); ++i) {
    EXPECT_EQ(la[i].tracker_name, "legs");
    EXPECT_EQ(la[i].utime, lb[i].utime);
    ASSERT_EQ(la[i].ntracks, lb[i].ntracks) << i;
    for (int j = 0; j < la[i].ntracks; ++j) {
      EXPECT_EQ(la[i].tracks[j].id, lb[i].tracks[j].id);
      EXPECT_EQ(la[i].tracks[j].x_m, lb[i].tracks[j].x_m);   // bit for bit
      EXPECT_EQ(la[i].tracks[j].vy_m_s, lb[i].tracks[j].vy_m_s);
    }
  }
  // The person is tracked at the end with the right velocity.
  ASSERT_EQ(la.back().ntracks, 1);
  EXPECT_NEAR(la.back().tracks[0].vx_m_s, 0.5, 0.1);
  EXPECT_NEAR(la.back().tracks[0].x_m, person_at(3.96).x_m, 0.06);
  // The output log refuses to be overwritten.
  EXPECT_ANY_THROW(tools::run_retrack(options(dir, "legs", "a.lcm")));
}

TEST(Retrack, BackgroundFileMustMatchAndTooShortALogCannotGiveOne) {
  const fs::path dir = scratch("bg");
  const auto cfg = test::nist_config();
  write_log(dir / "in.lcm", cfg);
  auto bad = test::empty_background(cfg.cell);
  bad.scanners[0].beam_count = 541;
  bad.scanners[0].ranges_m.resize(541);
  core::save_background(bad, dir / "bad_bg.yaml");
  auto o = options(dir, "legs", "x.lcm");
  o.background_file = dir / "bad_bg.yaml";
  EXPECT_THROW(tools::run_retrack(o), config::ConfigError);
  auto o2 = options(dir, "legs", "y.lcm");
  o2.background_frames = 1000;
  EXPECT_THROW(tools::run_retrack(o2), std::runtime_error);
}

// Scans the cell's geometry refuses: the error says how many and why (here
// the left scanner's start angle), not only "got 0".
TEST(Retrack, NoGoodScansSaysWhyTheScansWereRefused) {
  const fs::path dir = scratch("refused");
  write_log(dir / "in.lcm", test::nist_config());
  auto o = options(dir, "legs", "x.lcm");
  o.config.cell.scanners[0].start_rad = core::deg_to_rad(-130.0);  // the log's left scans start at -135
  try {
    tools::run_retrack(o);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("need 10 good scans per scanner, got left=0 right=10; left: 100 scans refused, the first: "
                        "scanner 'left': angles differ: start angle (beam 0) -135 deg, configured -130 deg"),
              std::string::npos)
        << what;
  }
}

TEST(Retrack, SavedBackgroundFromTheLogGivesTheSameTracksAsAFile) {
  const fs::path dir = scratch("save");
  const auto cfg = test::nist_config();
  write_log(dir / "in.lcm", cfg);
  auto o = options(dir, "legs", "from_log.lcm");
  o.save_background = dir / "bg.yaml";
  tools::run_retrack(o);
  auto f = options(dir, "legs", "from_file.lcm");
  f.background_file = dir / "bg.yaml";
  const auto s = tools::run_retrack(f);
  EXPECT_NE(s.background_source.find("from file"), std::string::npos) << s.background_source;
  const auto a = lists_on(dir / "from_log.lcm", "TRACKS"), b = lists_on(dir / "from_file.lcm", "TRACKS");
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].ntracks, b[i].ntracks) << i;
    for (int j = 0; j < a[i].ntracks; ++j) EXPECT_NEAR(a[i].tracks[j].x_m, b[i].tracks[j].x_m, 1e-6);
  }
}

TEST(TrackCompare, BothImplementationsSideBySideOnTheRetrackedLog) {
  const fs::path dir = scratch("cmp");
  const auto cfg = test::nist_config();
  write_log(dir / "in.lcm", cfg);
  auto o = options(dir, "legs", "legs.lcm");
  tools::run_retrack(o);
  o.log = dir / "legs.lcm";
  o.out = dir / "both.lcm";
  o.impl = "pcl";
  o.tracks_channel = "TRACKS_PCL";
  o.occlusion_channel = "OCCLUSION_PCL";
  tools::run_retrack(o);

  tools::CompareOptions co;
  co.tracks_channels = {"TRACKS", "TRACKS_PCL"};
  const auto r = tools::compare_tracks(dir / "both.lcm", co);
  EXPECT_EQ(r.truth_samples, 400);
  ASSERT_EQ(r.channels.size(), 2u);
  for (const auto& c : r.channels) {
    SCOPED_TRACE(c.channel);
    EXPECT_EQ(c.lists, 200);
    // The person is in view from instant 15 (0.6 s) of 100, two lists (one per
    // scanner) each; confirmation takes 3 measurements: misses are those first lists only.
    EXPECT_EQ(c.mot.truth_objects, 170);
    EXPECT_LE(c.mot.misses, 4);
    EXPECT_EQ(c.mot.false_positives, 0);
    EXPECT_EQ(c.mot.id_switches, 0);
    EXPECT_GE(c.mot.mota, 0.95);
    EXPECT_LE(c.mot.motp_m, 0.05);
    EXPECT_GE(c.processing_p99_us, c.processing_p50_us);
  }
  EXPECT_EQ(r.channels[0].tracker_name, "legs");
  EXPECT_EQ(r.channels[1].tracker_name, "pcl");
  const std::string table = tools::format_table(r, 0.5);
  EXPECT_NE(table.find("TRACKS_PCL"), std::string::npos);
  const std::string text = tools::to_json(r, co);
  nlohmann::json json = nlohmann::json::parse(text);
  EXPECT_EQ(json["gate_m"], co.gate_m) << text;
  EXPECT_EQ(json["truth_channel"], "GROUND_TRUTH");
  ASSERT_EQ(json["channels"].size(), 2u);
  nlohmann::json& pcl = json["channels"]["TRACKS_PCL"];
  EXPECT_EQ(pcl["tracker_name"], "pcl");
  EXPECT_EQ(pcl["mota"], r.channels[1].mot.mota);  // the double exactly
  EXPECT_EQ(pcl["truth_objects"], 170);
  EXPECT_EQ(pcl["processing_time_p99_us"], r.channels[1].processing_p99_us);
}

TEST(ReceiveClock, JitterBackIsCountedAndTimeNeverGoesBack) {
  tools::ReceiveClock c;
  ASSERT_TRUE(c.advance(1'000'000));
  ASSERT_TRUE(c.advance(1'000'500));
  ASSERT_TRUE(c.advance(1'000'488));   // 12 us back: the logger's threads
  EXPECT_EQ(c.now_utime(), 1'000'500);
  EXPECT_EQ(c.last_us(), 1'000'488);
  ASSERT_TRUE(c.advance(1'000'490));   // still behind the maximum: not a new step back
  EXPECT_EQ(c.now_utime(), 1'000'500);
  ASSERT_TRUE(c.advance(1'000'600));
  EXPECT_EQ(c.now_utime(), 1'000'600);
  EXPECT_EQ(c.backsteps(), 1);
  EXPECT_EQ(c.max_backstep_us(), 12);
}

TEST(ReceiveClock, AStepBackBeyondTheLimitIsRefusedAndChangesNothing) {
  tools::ReceiveClock c;
  ASSERT_TRUE(c.advance(5'000'000));
  ASSERT_TRUE(c.advance(5'000'000 - tools::kMaxTimeBackstepUs));   // exactly the limit: jitter
  EXPECT_EQ(c.backsteps(), 1);
  EXPECT_FALSE(c.advance(5'000'000 - tools::kMaxTimeBackstepUs - 1 - tools::kMaxTimeBackstepUs));
  EXPECT_EQ(c.refused_backstep_us(), tools::kMaxTimeBackstepUs + 1);
  EXPECT_EQ(c.backsteps(), 1);
  EXPECT_EQ(c.now_utime(), 5'000'000);
  EXPECT_EQ(c.last_us(), 5'000'000 - tools::kMaxTimeBackstepUs);
}

}  // namespace
