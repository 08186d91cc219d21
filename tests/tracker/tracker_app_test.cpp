// The live tracker process class over memq:// LCM with a manual clock:
// subscriptions, scan verification, signed TRACKS/OCCLUSION/HEALTH
// publishing, background recording, configuration loading.
#include "tracker_app.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "background_recording.hpp"
#include "common/health_test_util.hpp"
#include "implementations.hpp"
#include "ssm/core/base/config.hpp"
#include "tracker_test_util.hpp"

namespace {

using namespace ssm;
using core::TimeUs;

template <class T>
struct Sink {
  std::vector<T> got;
  std::vector<std::vector<std::uint8_t>> bytes;   // as received, for tag checks
  void on(const lcm::ReceiveBuffer* rb, const std::string&, const T* m) {
    got.push_back(*m);
    const auto* p = static_cast<const std::uint8_t*>(rb->data);
    bytes.emplace_back(p, p + rb->data_size);
  }
};

// The accepting side of a tracker output, as the monitor configures it (sender tracker, demo key).
common::SignedInput tracker_output(const std::string& channel) {
  common::InputAuth a;
  a.sender = "tracker";
  a.keys = {test::demo_key()};
  a.max_age_us = 2'000'000;
  a.max_future_us = 200'000;
  return common::SignedInput(channel, a, nullptr, "");
}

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
  test::ScanSigners drivers(cfg.cell);
  for (int k = 0; k < 8; ++k) {
    const TimeUs t = clock.now_utime();
    for (const auto& s : cfg.cell.scanners) drivers.publish(lcm, s.id, test::scan_msg(cfg.cell, s, people, t, k), t);
    clock.advance_us(1000);
    app.step(0);
    app.step(0);   // our own publications come back through memq
    clock.advance_us(39'000);
  }
  // A list per scan; both scanners stamp the same instant, so right's frame is
  // 1 us after left's (frame stamps strictly increase).
  ASSERT_EQ(tracks.got.size(), 16u);
  EXPECT_EQ(tracks.got.back().status, ssm::track_list_t::STATUS_OK);
  // Every TRACKS and OCCLUSION message is signed by `tracker` and verifies with the demo key.
  auto tracks_in = tracker_output("TRACKS_TEST");
  auto occl_in = tracker_output("OCCLUSION_TEST");
  for (std::size_t i = 0; i < tracks.got.size(); ++i) {
    EXPECT_EQ(tracks.got[i].sender, "tracker");
    EXPECT_TRUE(tracks_in.accept(tracks.bytes[i].data(), tracks.bytes[i].size(), tracks.got[i], clock.now_utime(),
                                 clock.now_mono()))
        << "TRACKS " << i;
  }
  for (std::size_t i = 0; i < occl.got.size(); ++i)
    EXPECT_TRUE(occl_in.accept(occl.bytes[i].data(), occl.bytes[i].size(), occl.got[i], clock.now_utime(),
                               clock.now_mono()))
        << "OCCLUSION " << i;
  EXPECT_EQ(tracks_in.verifier().accepted(), 16);
  EXPECT_EQ(occl_in.verifier().accepted(), 16);
  // The scans were received 1 ms after they were sent: the skew estimate says
  // the scanner's clock is 1 ms behind, so its stamps move 1 ms later on ours.
  // scan_utimes keep the stamps as the driver made them (the scans' identity in a log).
  EXPECT_EQ(tracks.got[14].utime, clock.now_utime() - 39'000);
  EXPECT_EQ(tracks.got.back().utime, clock.now_utime() - 39'000 + 1);
  EXPECT_EQ(tracks.got.back().scan_utimes[0], clock.now_utime() - 40'000);
  ASSERT_EQ(tracks.got.back().ntracks, 1);
  EXPECT_NEAR(tracks.got.back().tracks[0].y_m, 2.0, 0.05);
  EXPECT_EQ(occl.got.size(), 16u);
  ASSERT_FALSE(health.got.empty());
  EXPECT_EQ(health.got[0].process, "tracker");
  EXPECT_EQ(health.got[0].instance, "TRACKS_TEST");

  // Both scanners go silent: FAULT lists and an ERROR HEALTH.
  clock.advance_us(600'000);
  app.step(0);
  app.step(0);
  ASSERT_GT(tracks.got.size(), 16u);
  EXPECT_EQ(tracks.got.back().status, ssm::track_list_t::STATUS_FAULT);
  ASSERT_GE(health.got.size(), 2u);
  EXPECT_EQ(health.got.back().level, ssm::health_t::LEVEL_ERROR);
  EXPECT_EQ(metric(health.got.back(), "scans_left"), 8.0);
  EXPECT_EQ(metric(health.got.back(), "frames"), 16.0);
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

TEST(TrackerApp, ANegativeArrayLengthFromAnyoneIsADecodeErrorNotACrash) {
  // Decoding comes before the signature check, so this needs no key: lcm-gen's
  // decode throws on it (tests/common/lcm_decode_test.cpp), the app must not.
  lcm::LCM lcm("memq://");
  common::ManualClock clock;
  const auto cfg = test::nist_config();
  tracker::TrackerApp app(lcm, clock, cfg, test::empty_background(cfg.cell),
                          tracker::tracker_implementations().create("legs", cfg.pipeline.cluster));
  ssm::laser_scan_t m{};
  m.scanner_id = "left";
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(m.getEncodedSize()));
  m.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  bytes[77] = bytes[78] = bytes[79] = bytes[80] = 0xFF;  // nranges = -1 (offset: lcm_decode_test.cpp)
  lcm.publish("SCAN_left", bytes.data(), static_cast<unsigned>(bytes.size()));
  EXPECT_NO_THROW(app.step(0));
  EXPECT_EQ(app.engine().counters().at("decode_errors"), 1.0);
}

// The app with both scanners' drivers signing, frames every 40 ms.
struct AppFixture {
  AppFixture()
      : lcm("memq://"),
        cfg(test::nist_config()),
        drivers(cfg.cell),
        app(lcm, clock, cfg, test::empty_background(cfg.cell),
            tracker::tracker_implementations().create("legs", cfg.pipeline.cluster)) {
    lcm.subscribe("TRACKS", &Sink<ssm::track_list_t>::on, &tracks);
    lcm.subscribe("HEALTH", &Sink<ssm::health_t>::on, &health);
  }
  // One frame: both scanners' signed scans stamped now, handled at once; then 40 ms pass.
  void frame(int k, const core::SynthScene& people) {
    const TimeUs t = clock.now_utime();
    for (const auto& s : cfg.cell.scanners) drivers.publish(lcm, s.id, test::scan_msg(cfg.cell, s, people, t, k), t);
    app.step(0);
    app.step(0);
    clock.advance_us(40'000);
  }
  double counter(const std::string& name) const {
    const auto it = app.engine().counters().find(name);
    return it == app.engine().counters().end() ? 0.0 : it->second;
  }

  lcm::LCM lcm;
  common::ManualClock clock{1'700'000'000'000'000};
  tracker::TrackerConfig cfg;
  test::ScanSigners drivers;
  tracker::TrackerApp app;
  Sink<ssm::track_list_t> tracks;
  Sink<ssm::health_t> health;
};

TEST(TrackerApp, ForgedAndUnsignedScansAreRejectedCountedAndFaultTracksForTheHoldTime) {
  AppFixture f;
  const auto people = test::one_person({0.0, 2.0});
  for (int k = 0; k < 5; ++k) f.frame(k, people);
  ASSERT_EQ(f.tracks.got.back().status, ssm::track_list_t::STATUS_OK);
  EXPECT_EQ(f.counter("scans_left"), 5.0);

  // A scan signed with another key, claiming to be scanner_left, and an unsigned one.
  const TimeUs t_forged = f.clock.now_utime();
  core::AuthKey other = test::demo_key();
  other[7] ^= 0x40;
  common::MessageSigner forger("scanner_left", other, 1'000'000'000);
  auto forged = test::scan_msg(f.cfg.cell, f.cfg.cell.scanners[0], test::one_person({1.0, 1.0}), t_forged, 99);
  forger.publish(f.lcm, "SCAN_left", forged, t_forged);
  const auto unsigned_scan = test::scan_msg(f.cfg.cell, f.cfg.cell.scanners[0], {}, t_forged + 10, 100);
  f.lcm.publish("SCAN_left", &unsigned_scan);
  f.app.step(0);
  EXPECT_EQ(f.counter("scans_left"), 5.0) << "a rejected scan entered the pipeline";
  EXPECT_EQ(f.app.scan_input(0).verifier().rejected(core::Rejection::kBadTag), 1);
  EXPECT_EQ(f.app.scan_input(0).verifier().rejected(core::Rejection::kUnsigned), 1);

  // Genuine frames go on, but every list is FAULT naming the channel, until
  // hold_s (1 s) has passed since the last rejection.
  const std::size_t before = f.tracks.got.size();
  for (int k = 5; k < 28; ++k) f.frame(k, people);   // 23 frames: to t_forged + 0.92 s
  ASSERT_GT(f.tracks.got.size(), before);
  for (std::size_t i = before; i < f.tracks.got.size(); ++i) {
    const auto& m = f.tracks.got[i];
    ASSERT_EQ(m.status, ssm::track_list_t::STATUS_FAULT) << i;
    EXPECT_NE(m.status_text.find("SCAN_left"), std::string::npos) << m.status_text;
    EXPECT_NE(m.status_text.find("rogue"), std::string::npos) << m.status_text;
    EXPECT_EQ(m.ntracks, 0);
  }
  EXPECT_EQ(f.counter("scans_left"), 5.0 + 23.0);
  // HEALTH: ERROR, one metric per reason of the channel.
  f.clock.advance_us(500'000);   // a HEALTH period (2 Hz) on the monotonic clock
  f.app.step(0);
  f.app.step(0);
  ASSERT_FALSE(f.health.got.empty());
  const auto& h = f.health.got.back();
  EXPECT_EQ(metric(h, "scan_left_rejected_bad_tag"), 1.0);
  EXPECT_EQ(metric(h, "scan_left_rejected_unsigned"), 1.0);
  EXPECT_EQ(metric(h, "scan_left_accepted"), 28.0);
  EXPECT_EQ(metric(h, "scan_right_accepted"), 28.0);

  // Past the hold (t_forged + 1.42 s now): OK again.
  f.tracks.got.clear();
  for (int k = 28; k < 32; ++k) f.frame(k, people);
  ASSERT_FALSE(f.tracks.got.empty());
  EXPECT_EQ(f.tracks.got.back().status, ssm::track_list_t::STATUS_OK) << f.tracks.got.back().status_text;
  EXPECT_EQ(f.tracks.got.back().ntracks, 1);
  EXPECT_NEAR(f.tracks.got.back().tracks[0].y_m, 2.0, 0.05);
}

TEST(TrackerApp, AValidlySignedScanFromAnotherSenderIsUnknownSender) {
  AppFixture f;
  for (int k = 0; k < 3; ++k) f.frame(k, {});
  // Signed with the cell's key, but by the right scanner's driver on the left channel.
  common::MessageSigner right_driver("scanner_right", test::demo_key(), 5'000'000);
  auto m = test::scan_msg(f.cfg.cell, f.cfg.cell.scanners[0], {}, f.clock.now_utime(), 50);
  right_driver.publish(f.lcm, "SCAN_left", m, f.clock.now_utime());
  f.app.step(0);
  EXPECT_EQ(f.app.scan_input(0).verifier().rejected(core::Rejection::kUnknownSender), 1);
  EXPECT_EQ(f.app.scan_input(0).verifier().rejected_total(), 1);
  EXPECT_EQ(f.counter("scans_left"), 3.0);
  f.frame(3, {});
  ASSERT_FALSE(f.tracks.got.empty());
  EXPECT_EQ(f.tracks.got.back().status, ssm::track_list_t::STATUS_FAULT);
  EXPECT_NE(f.tracks.got.back().status_text.find("unknown_sender"), std::string::npos) << f.tracks.got.back().status_text;
}

TEST(TrackerApp, AScannerClockAheadIsAClockSkewFaultAndItsStampsAreMovedOntoOurClock) {
  AppFixture f;
  const auto people = test::one_person({0.0, 2.0});
  // The left driver's host is 0.1 s ahead: its scan stamps and sent_utime are
  // 0.1 s later than ours for the same instant. Above the skew bound
  // (max_clock_skew_s 0.05) but inside the age window (max_future_s 0.2): the
  // scans are genuine and accepted, the fault is the clock's. (A host ahead by
  // more than max_future_s has its scans rejected as out_of_window: rogue.)
  for (int k = 0; k < 3; ++k) {
    const TimeUs t = f.clock.now_utime();
    const auto& left = f.cfg.cell.scanners[0];
    const auto& right = f.cfg.cell.scanners[1];
    f.drivers.publish(f.lcm, "left", test::scan_msg(f.cfg.cell, left, people, t + 100'000, k), t + 100'000);
    f.drivers.publish(f.lcm, "right", test::scan_msg(f.cfg.cell, right, people, t, k), t);
    f.app.step(0);
    f.app.step(0);
    ASSERT_EQ(f.tracks.got.size(), 2u * (k + 1));
    // Both scans are of the instant t on our clock: left's list stamped t,
    // right's 1 us later (frame stamps strictly increase).
    const auto& l = f.tracks.got[f.tracks.got.size() - 2];
    const auto& m = f.tracks.got.back();
    EXPECT_EQ(l.utime, t) << k;
    ASSERT_EQ(l.nscans, 1);
    EXPECT_EQ(l.scan_utimes[0], t + 100'000);  // as the left driver stamped it
    EXPECT_EQ(m.utime, t + 1) << k;
    ASSERT_EQ(m.nscans, 1);
    EXPECT_EQ(m.scan_utimes[0], t);
    for (const auto* list : {&l, &m}) {
      EXPECT_EQ(list->status, ssm::track_list_t::STATUS_FAULT);
      EXPECT_NE(list->status_text.find("clock skew"), std::string::npos) << list->status_text;
      EXPECT_NE(list->status_text.find("scanner_left"), std::string::npos) << list->status_text;
      EXPECT_EQ(list->status_text.find("scanner_right"), std::string::npos) << list->status_text;
    }
    f.clock.advance_us(40'000);
  }
  EXPECT_EQ(f.app.scan_input(0).verifier().rejected_total(), 0) << "skewed but genuine scans are accepted";
  EXPECT_EQ(f.counter("scans_left"), 3.0);
}

TEST(BackgroundRecording, RecordsNFramesOfEveryScannerSkippingBadScans) {
  lcm::LCM lcm("memq://");
  common::ManualClock clock;
  const auto cfg = test::nist_config();
  tracker::BackgroundRecording rec(lcm, clock, cfg, 3);
  test::ScanSigners drivers(cfg.cell);
  for (int k = 0; k < 4 && !rec.done(); ++k) {
    for (const auto& s : cfg.cell.scanners) {
      auto m = test::scan_msg(cfg.cell, s, {}, clock.now_utime() + k * 40'000, k);
      if (k == 0 && s.id == "right") m.ranges_m[10] = -2.0f;   // skipped
      drivers.publish(lcm, s.id, m, clock.now_utime());
    }
    // An unsigned scan (a person at 1 m) never enters the background.
    const auto forged = test::scan_msg(cfg.cell, cfg.cell.scanners[0], test::one_person({-1.3, 0.0}), clock.now_utime() + k * 40'000 + 1);
    lcm.publish("SCAN_left", &forged);
    for (int i = 0; i < 3; ++i) rec.step(0);   // one message per step
  }
  EXPECT_TRUE(rec.done());
  EXPECT_EQ(rec.recorder().frames("left"), 4);
  EXPECT_EQ(rec.recorder().frames("right"), 3);
  EXPECT_EQ(rec.rejected(), 1.0 + 4.0);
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

// `background: none` is a word, not a file next to the config; a file there is found relative to it.
TEST(TrackerConfig, BackgroundNoneStaysAWordAndAFileIsResolvedNextToTheConfig) {
  const auto dir = test::scratch_dir("ssm_trk_bg", "cfg");
  const std::string nist = test::nist_yaml_text();
  std::ofstream(dir / "bg.yaml") << "# a background\n";
  std::ofstream(dir / "none") << "# not what `none` means\n";
  for (const std::string value : {"none", "bg.yaml"}) {
    std::ofstream(dir / "tracker.yaml") << nist << "background: " << value << "\n";
    const auto cfg = tracker::load_tracker_config(dir / "tracker.yaml");
    EXPECT_EQ(cfg.background_file, value == "none" ? std::filesystem::path("none") : dir / "bg.yaml") << value;
  }
}

TEST(TrackerConfig, EveryProblemIsListedByKeyPath) {
  const auto file = std::filesystem::temp_directory_path() / ("ssm_trk_cfg_" + std::to_string(getpid()) + ".yaml");
  {
    std::ofstream o(file);
    o << "cell: " << test::source("config/cells/nist_testbed.yaml") << "\n"
      << "colour: red\n"
      << "assembler: {max_wait_s: -1}\n"
      << "pipeline: {tracks: {confirm_hits: 0}, legs: {min_points: 0, min_thickness_ratio: -0.1}}\n";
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
    EXPECT_NE(what.find("pipeline.legs.min_thickness_ratio"), std::string::npos) << what;
  }
  std::filesystem::remove(file);
  // The shipped config has no shape test (its background leaves only what changed).
  const auto shipped = test::nist_config();
  EXPECT_EQ(shipped.pipeline.legs.min_thickness_ratio, 0.0);
  EXPECT_EQ(shipped.pipeline.legs.straight_min_width_m, 0.1);
}

TEST(TrackerConfig, AuthenticationSectionsAreRequiredAndCheckedAgainstTheCell) {
  const auto dir = test::scratch_dir("ssm_trk_auth", "cfg");
  const auto file = dir / "tracker.yaml";
  {
    std::ofstream o(file);
    o << "cell: " << test::source("config/cells/nist_testbed.yaml") << "\n"
      << "scans: {key_files: [" << test::source("config/keys/demo_cell.key") << "], senders: {left: scanner_left, middle: x}}\n"
      << "auth: {max_age_s: 2.0, max_future_s: -1, hold_s: 1.0}\n";
  }
  try {
    tracker::load_tracker_config(file);
    FAIL() << "accepted a config without signing and with a sender missing";
  } catch (const config::ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("scans.senders.right"), std::string::npos) << what;
    EXPECT_NE(what.find("scans.senders.middle"), std::string::npos) << what;
    EXPECT_NE(what.find("auth.max_future_s"), std::string::npos) << what;
    EXPECT_NE(what.find("auth.max_clock_skew_s"), std::string::npos) << what;
    EXPECT_NE(what.find("signing"), std::string::npos) << what;
  }
  const auto cfg = test::nist_config();
  EXPECT_EQ(cfg.scan_input_auth("left").sender, "scanner_left");
  EXPECT_EQ(cfg.scan_input_auth("right").sender, "scanner_right");
  EXPECT_EQ(cfg.scan_input_auth("right").max_age_us, 2'000'000);
  EXPECT_EQ(cfg.scan_input_auth("right").max_clock_skew_us, 50'000);
  ASSERT_EQ(cfg.scan_auth.keys.size(), 1u);
  EXPECT_EQ(cfg.scan_auth.keys[0], test::demo_key());
  EXPECT_EQ(cfg.signing.sender, "tracker");
  EXPECT_EQ(cfg.signing.key, test::demo_key());
  std::filesystem::remove_all(dir);
}

}  // namespace
