// The live tracker process class over memq:// LCM with a manual clock:
// subscriptions, TRACKS/OCCLUSION/HEALTH publishing, background recording,
// configuration loading.
#include "tracker_app.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "background_recording.hpp"
#include "common/health_test_util.hpp"
#include "implementations.hpp"
#include "ssm/core/config.hpp"
#include "tracker_test_util.hpp"

namespace {

using namespace ssm;
using core::TimeUs;

template <class T>
struct Sink {
  std::vector<T> got;
  void on(const lcm::ReceiveBuffer*, const std::string&, const T* m) { got.push_back(*m); }
};

using ssm::test::metric;

TEST(TrackerApp, SubscribesToTheCellsScannersAndPublishesTracksOcclusionHealth) {
  lcm::LCM lcm("memq://");
  ASSERT_TRUE(lcm.good());
  common::ManualClock clock(1'700'000'000'000'000);
  auto cfg = test::nist_config();
  cfg.channels.tracks = "TRACKS_TEST";
  cfg.channels.occlusion = "OCCLUSION_TEST";
  Sink<ssm::track_list_t> tracks;
  Sink<ssm::occlusion_map_t> occl;
  Sink<ssm::health_t> health;
  lcm.subscribe("TRACKS_TEST", &Sink<ssm::track_list_t>::on, &tracks);
  lcm.subscribe("OCCLUSION_TEST", &Sink<ssm::occlusion_map_t>::on, &occl);
  lcm.subscribe("HEALTH", &Sink<ssm::health_t>::on, &health);
  tracker::TrackerApp app(lcm, clock, cfg, test::empty_background(cfg.cell),
                          tracker::tracker_implementations().create("legs", cfg.pipeline.cluster));
  const auto people = test::one_person({0.0, 2.0});
  for (int k = 0; k < 8; ++k) {
    const TimeUs t = clock.now_utime();
    for (const auto& s : cfg.cell.scanners) {
      const auto m = test::scan_msg(cfg.cell, s, people, t, k);
      lcm.publish("SCAN_" + s.id, &m);
    }
    clock.advance_us(1000);
    app.step(0);
    app.step(0);   // our own publications come back through memq
    clock.advance_us(39'000);
  }
  ASSERT_EQ(tracks.got.size(), 8u);
  EXPECT_EQ(tracks.got.back().status, ssm::track_list_t::STATUS_OK);
  ASSERT_EQ(tracks.got.back().ntracks, 1);
  EXPECT_NEAR(tracks.got.back().tracks[0].y_m, 2.0, 0.05);
  EXPECT_EQ(occl.got.size(), 8u);
  ASSERT_FALSE(health.got.empty());
  EXPECT_EQ(health.got[0].process, "tracker");
  EXPECT_EQ(health.got[0].instance, "TRACKS_TEST");

  // Both scanners go silent: FAULT lists and an ERROR HEALTH.
  clock.advance_us(600'000);
  app.step(0);
  app.step(0);
  ASSERT_GT(tracks.got.size(), 8u);
  EXPECT_EQ(tracks.got.back().status, ssm::track_list_t::STATUS_FAULT);
  ASSERT_GE(health.got.size(), 2u);
  EXPECT_EQ(health.got.back().level, ssm::health_t::LEVEL_ERROR);
  EXPECT_EQ(metric(health.got.back(), "scans_left"), 8.0);
  EXPECT_EQ(metric(health.got.back(), "frames"), 8.0);
}

TEST(TrackerApp, UndecodableScanMessageIsCountedNotACrash) {
  lcm::LCM lcm("memq://");
  common::ManualClock clock;
  const auto cfg = test::nist_config();
  tracker::TrackerApp app(lcm, clock, cfg, test::empty_background(cfg.cell),
                          tracker::tracker_implementations().create("legs", cfg.pipeline.cluster));
  const char junk[] = "not a laser scan";
  lcm.publish("SCAN_left", junk, sizeof junk);
  app.step(0);
  EXPECT_EQ(app.engine().counters().at("decode_errors"), 1.0);
}

TEST(BackgroundRecording, RecordsNFramesOfEveryScannerSkippingBadScans) {
  lcm::LCM lcm("memq://");
  common::ManualClock clock;
  const auto cfg = test::nist_config();
  tracker::BackgroundRecording rec(lcm, clock, cfg, 3);
  for (int k = 0; k < 4 && !rec.done(); ++k) {
    for (const auto& s : cfg.cell.scanners) {
      auto m = test::scan_msg(cfg.cell, s, {}, clock.now_utime() + k * 40'000, k);
      if (k == 0 && s.id == "right") m.ranges_m[10] = -2.0f;   // skipped
      lcm.publish("SCAN_" + s.id, &m);
    }
    rec.step(0);
    rec.step(0);
  }
  EXPECT_TRUE(rec.done());
  EXPECT_EQ(rec.recorder().frames("left"), 4);
  EXPECT_EQ(rec.recorder().frames("right"), 3);
  EXPECT_EQ(rec.rejected(), 1.0);
  const auto file = std::filesystem::temp_directory_path() / ("ssm_bg_test_" + std::to_string(getpid()) + ".yaml");
  EXPECT_EQ(rec.run(file), 0);
  const auto bg = tracker::load_matching_background(file, cfg.cell);
  EXPECT_EQ(bg.frames, 3);
  ASSERT_EQ(bg.scanners.size(), 2u);
  // The column of the other scanner: left scanner at -2.3 faces +x; right column at 2.5, r 0.15.
  EXPECT_NEAR(bg.scanners[0].ranges_m[540], 2.5 - 0.15 + 2.3, 0.02);
  std::filesystem::remove(file);
}

TEST(TrackerConfig, NistConfigLoadsAndCellCanComeFromAScenario) {
  const auto cfg = test::nist_config();
  ASSERT_EQ(cfg.cell.scanners.size(), 2u);
  EXPECT_EQ(cfg.cell.scanners[0].id, "left");
  EXPECT_EQ(cfg.impl, "legs");
  EXPECT_EQ(cfg.scan_channel("right"), "SCAN_right");
  EXPECT_DOUBLE_EQ(cfg.assembler.silent_timeout_s, 0.2);
  EXPECT_TRUE(cfg.background_file.empty());
  const auto sc = tracker::load_tracker_config(test::source("config/tracker/nist.yaml"),
                                               test::source("config/scenarios/nist_dynamic_1.0.yaml"));
  ASSERT_EQ(sc.cell.scanners.size(), 2u);
  EXPECT_EQ(sc.cell.scanners[1].port, 2112);
}

TEST(TrackerConfig, EveryProblemIsListedByKeyPath) {
  const auto file = std::filesystem::temp_directory_path() / ("ssm_trk_cfg_" + std::to_string(getpid()) + ".yaml");
  {
    std::ofstream o(file);
    o << "cell: " << test::source("config/cells/nist_testbed.yaml") << "\n"
      << "colour: red\n"
      << "assembler: {max_wait_s: -1}\n"
      << "pipeline: {tracks: {confirm_hits: 9, confirm_window: 5}, legs: {min_points: 0}}\n";
  }
  try {
    tracker::load_tracker_config(file);
    FAIL() << "accepted a bad config";
  } catch (const config::ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("colour"), std::string::npos) << what;
    EXPECT_NE(what.find("assembler.max_wait_s"), std::string::npos) << what;
    EXPECT_NE(what.find("pipeline.tracks.confirm_hits"), std::string::npos) << what;
    EXPECT_NE(what.find("pipeline.legs.min_points"), std::string::npos) << what;
  }
  std::filesystem::remove(file);
}

}  // namespace
