// ssm_monitor app over memq:// with a ManualClock. Expected values by hand from
// the worked example (static, K_H 2.0, K_R 0.5, T_R 0.41, A 5, C 0.9 -> S 2.15 m):
//   RESUME needs D >= 2.15 + hysteresis 0.2 = 2.35 m for the hold time (1 s);
//   SLOW 0.25: S = 2 (0.41 + 0.05) + 0.1025 + 0.00625 + 0.9 = 1.92875 m;
//   SLOW 0.1:  S = 2 (0.41 + 0.02) + 0.041 + 0.001 + 0.9 = 1.802 m;
//   even K_R = 0 needs K_H T_R + C = 1.72 m.
#include <gtest/gtest.h>

#include <lcm/lcm-cpp.hpp>

#include <limits>
#include <vector>

#include "ssm/common/clock.hpp"
#include "ssm/core/safety/command_gate.hpp"
#include "ssm/health_t.hpp"
#include "common/auth_test_util.hpp"
#include "ssm/common/command_codec.hpp"
#include "ssm/common/signed_channel.hpp"
#include "ssm_monitor/lcm_convert.hpp"
#include "ssm_monitor/monitor_app.hpp"
#include "monitor_messages.hpp"
#include "../core/safety/monitor_test_util.hpp"

namespace ssm::monitor {
namespace {

using core::CommandOp;
using core::TimeUs;

using ssm::test::test_key;

// The core tests' worked-example configuration, so both test the same numbers.
MonitorSettings test_settings() {
  MonitorSettings s;
  s.decision = core::testing::worked_example_config();
  s.key = test_key();
  s.sender = "ssm_monitor";
  common::InputAuth a;
  a.keys = {test_key()};
  a.max_age_us = 2'000'000;
  a.max_future_us = 200'000;
  a.max_clock_skew_us = 50'000;
  a.sender = "tracker";
  s.tracks_auth = s.occlusion_auth = a;
  a.sender = "robot_bridge";
  s.robot_auth = a;
  return s;
}

struct Received {
  std::vector<ssm::ssm_command_t> commands;
  std::vector<ssm::ssm_status_t> statuses;
  std::vector<ssm::health_t> health;
  void on_command(const lcm::ReceiveBuffer*, const std::string&, const ssm::ssm_command_t* m) {
    commands.push_back(*m);
  }
  void on_status(const lcm::ReceiveBuffer*, const std::string&, const ssm::ssm_status_t* m) {
    statuses.push_back(*m);
  }
  void on_health(const lcm::ReceiveBuffer*, const std::string&, const ssm::health_t* m) { health.push_back(*m); }
};

class MonitorAppTest : public ::testing::Test {
 protected:
  lcm::LCM lcm{"memq://"};
  common::ManualClock clock;
  Received rx;
  // The cell's real publishers, signing with the cell key.
  common::MessageSigner tracker{"tracker", test_key(), 1000};
  common::MessageSigner bridge{"robot_bridge", test_key(), 1000};

  void SetUp() override {
    ASSERT_TRUE(lcm.good());
    lcm.subscribe("SSM_COMMAND", &Received::on_command, &rx);
    lcm.subscribe("SSM_STATUS", &Received::on_status, &rx);
    lcm.subscribe("HEALTH", &Received::on_health, &rx);
  }
  TimeUs now() const { return clock.now_utime(); }
  void drain(MonitorApp& app) {
    app.spin_once(0);
    while (lcm.handleTimeout(0) > 0) {}
  }
  void publish_robot(TimeUs utime, double speed_m_s = 0.5) {
    ssm::robot_circles_t m = test::still_tool(utime, speed_m_s);
    bridge.publish(lcm, "ROBOT_CIRCLES", m, now());
  }
  // One track at (x, 0) (none when x < 0), radius 0.2, no covariance.
  void publish_tracks(TimeUs utime, double x_m, int8_t status = ssm::track_list_t::STATUS_OK,
                      const std::string& channel = "TRACKS") {
    ssm::track_list_t m{};
    m.utime = utime;
    m.tracker_name = "test";
    m.status = status;
    m.status_text = status == ssm::track_list_t::STATUS_FAULT ? "scanner left silent" : "";
    if (x_m >= 0) m.tracks.push_back(test::confirmed_person(7, x_m, 0.2));
    m.ntracks = static_cast<int32_t>(m.tracks.size());
    m.nscans = 0;
    tracker.publish(lcm, channel, m, now());
  }
  // Fresh inputs at the clock's time, then one spin.
  void step(MonitorApp& app, double x_m, TimeUs advance_us = 0) {
    clock.advance_us(advance_us);
    publish_tracks(now(), x_m);  // tracks first: their decision sees a 40 ms old robot sample
    publish_robot(now());
    drain(app);
  }
  // Runs with fresh inputs every 40 ms for `seconds`.
  void run_for(MonitorApp& app, double x_m, double seconds) {
    for (TimeUs t = 0; t < core::s_to_us(seconds); t += 40'000) step(app, x_m, 40'000);
  }
  const ssm::ssm_command_t& last_command() const { return rx.commands.back(); }
  // Brings the monitor to RUN: a clear cell for longer than the hold time.
  void reach_run(MonitorApp& app) {
    step(app, -1);
    run_for(app, -1, 1.1);
    ASSERT_EQ(last_command().op, ssm::ssm_command_t::OP_RESUME) << last_command().reason;
  }
};

// LCM's encoding is deterministic: re-encoding what was received gives the bytes that were signed.
template <typename Msg>
bool verifies(const Msg& m, const core::AuthKey& key) {
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(m.getEncodedSize()));
  m.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  const core::AuthKey keys[] = {key};
  return common::check_bytes(bytes.data(), bytes.size(), keys) == core::TagCheck::kValid;
}

TEST_F(MonitorAppTest, StopsAtStartUpUntilEveryInputIsHealthy) {
  MonitorApp app(lcm, clock, test_settings());
  while (lcm.handleTimeout(0) > 0) {}
  ASSERT_EQ(rx.commands.size(), 1u);  // published at construction, before any input
  EXPECT_EQ(last_command().op, ssm::ssm_command_t::OP_STOP);
  EXPECT_NE(last_command().reason.find("start-up"), std::string::npos) << last_command().reason;

  publish_robot(now());
  drain(app);
  EXPECT_EQ(app.decision().command.op, CommandOp::kStop);
  EXPECT_NE(app.decision().reason.find("no tracks"), std::string::npos) << app.decision().reason;

  // Every input healthy and the cell clear: still STOP for the hold time, then RESUME.
  step(app, -1);
  EXPECT_EQ(app.decision().command.op, CommandOp::kStop);
  EXPECT_TRUE(app.decision().holding);
  run_for(app, -1, 0.96);
  EXPECT_EQ(last_command().op, ssm::ssm_command_t::OP_STOP);
  run_for(app, -1, 0.08);
  EXPECT_EQ(last_command().op, ssm::ssm_command_t::OP_RESUME) << last_command().reason;
  EXPECT_TRUE(verifies(last_command(), test_key()));
  EXPECT_EQ(last_command().sender, "ssm_monitor");
}

TEST_F(MonitorAppTest, StopsOnAnApproachingTrackAtOnce) {
  MonitorApp app(lcm, clock, test_settings());
  reach_run(app);
  // Walking in at 1 m/s (static mode uses K_H 2.0 regardless): 3.0 m RUN,
  // 2.0 m SLOW 0.25 (S 1.929), 1.5 m STOP (even K_R = 0 needs 1.72 m).
  step(app, 3.0, 40'000);
  EXPECT_EQ(last_command().op, ssm::ssm_command_t::OP_RESUME);
  step(app, 2.0, 40'000);
  EXPECT_EQ(last_command().op, ssm::ssm_command_t::OP_SLOW);
  EXPECT_DOUBLE_EQ(last_command().speed_limit_m_s, 0.25);
  const std::size_t before = rx.commands.size();
  clock.advance_us(40'000);
  publish_tracks(now(), 1.5);  // the tracks alone decide: no robot message needed
  drain(app);
  ASSERT_GT(rx.commands.size(), before);  // published on the change, not at the next heartbeat
  EXPECT_EQ(last_command().op, ssm::ssm_command_t::OP_STOP);
  publish_robot(now());  // fresh robot sample: no age term in C
  drain(app);
  EXPECT_EQ(last_command().op, ssm::ssm_command_t::OP_STOP);
  EXPECT_EQ(last_command().object_id, 7);
  EXPECT_EQ(last_command().robot_circle, "tool");
  EXPECT_TRUE(verifies(last_command(), test_key()));
  // The status explains it: D 1.5, S at the programmed speed 2.15 and its terms.
  const auto& st = rx.statuses.back();
  EXPECT_EQ(st.state, ssm::ssm_status_t::STATE_STOP);
  ASSERT_EQ(st.npairs, 1);
  EXPECT_EQ(st.decisive_pair, 0);
  EXPECT_NEAR(st.pairs[0].distance_m, 1.5, 1e-9);
  EXPECT_NEAR(st.pairs[0].separation_m, 2.15, 1e-9);
  EXPECT_NEAR(st.pairs[0].human_term_m, 2.0 * 0.51, 1e-9);
  EXPECT_NEAR(st.pairs[0].robot_term_m, 0.205, 1e-9);
  EXPECT_NEAR(st.pairs[0].braking_m, 0.025, 1e-9);
  EXPECT_NEAR(st.pairs[0].intrusion_m, 0.9, 1e-9);
  EXPECT_NEAR(st.min_margin_m, 1.5 - 2.15, 1e-9);
}

TEST_F(MonitorAppTest, ResumesAfterTheRetreatPlusHysteresisAndHold) {
  MonitorApp app(lcm, clock, test_settings());
  reach_run(app);
  step(app, 1.5, 40'000);
  ASSERT_EQ(last_command().op, ssm::ssm_command_t::OP_STOP);
  // 2.30 m: D > S = 2.15 but not by the 0.2 m hysteresis -> SLOW 0.25 is the
  // best release (1.929 + 0.2 <= 2.30), after the hold.
  run_for(app, 2.30, 0.96);
  EXPECT_EQ(last_command().op, ssm::ssm_command_t::OP_STOP) << last_command().reason;
  run_for(app, 2.30, 0.08);
  EXPECT_EQ(last_command().op, ssm::ssm_command_t::OP_SLOW) << last_command().reason;
  // 2.40 m >= 2.35 m: RESUME, again only after a further hold time.
  run_for(app, 2.40, 0.96);
  EXPECT_EQ(last_command().op, ssm::ssm_command_t::OP_SLOW) << last_command().reason;
  run_for(app, 2.40, 0.08);
  EXPECT_EQ(last_command().op, ssm::ssm_command_t::OP_RESUME) << last_command().reason;
}

TEST_F(MonitorAppTest, StaleTracksStopWithTheReasonOnTheTimer) {
  MonitorApp app(lcm, clock, test_settings());
  reach_run(app);
  const TimeUs last_tracks = now();
  // Only the robot keeps publishing; no tracks for longer than 0.3 s.
  for (int i = 0; i < 7; ++i) {
    clock.advance_us(40'000);
    publish_robot(now());
    drain(app);
  }
  EXPECT_EQ(last_command().op, ssm::ssm_command_t::OP_RESUME);  // 0.28 s: not yet
  clock.set_us(last_tracks + 300'001 + 20'000);
  drain(app);  // no input at all: the timer decides
  EXPECT_EQ(last_command().op, ssm::ssm_command_t::OP_STOP);
  EXPECT_NE(last_command().reason.find("tracks stale"), std::string::npos) << last_command().reason;
  EXPECT_TRUE(verifies(last_command(), test_key()));
}

TEST_F(MonitorAppTest, StaleRobotAndTrackerFaultStop) {
  MonitorApp app(lcm, clock, test_settings());
  reach_run(app);
  clock.advance_us(40'000);
  publish_tracks(now(), -1, ssm::track_list_t::STATUS_FAULT);
  publish_robot(now());
  drain(app);
  EXPECT_EQ(last_command().op, ssm::ssm_command_t::OP_STOP);
  EXPECT_NE(last_command().reason.find("tracker fault: scanner left silent"), std::string::npos)
      << last_command().reason;

  reach_run(app);
  for (int i = 0; i < 6; ++i) {
    clock.advance_us(40'000);
    publish_tracks(now(), -1);
    drain(app);
  }
  EXPECT_EQ(last_command().op, ssm::ssm_command_t::OP_STOP);
  EXPECT_NE(last_command().reason.find("robot circles stale"), std::string::npos) << last_command().reason;
}

TEST_F(MonitorAppTest, EveryCommandIsSignedWithIncreasingSeq) {
  MonitorApp app(lcm, clock, test_settings());
  reach_run(app);
  step(app, 1.5, 40'000);
  run_for(app, 5.0, 1.2);
  ASSERT_GT(rx.commands.size(), 20u);
  for (std::size_t i = 0; i < rx.commands.size(); ++i) {
    const auto& m = rx.commands[i];
    EXPECT_TRUE(verifies(m, test_key())) << "command " << i;
    if (i > 0) {
      EXPECT_GT(m.sender_seq, rx.commands[i - 1].sender_seq);
    }
    EXPECT_LE(m.utime, now());
  }
  // Altered or signed with another key: the tag no longer matches.
  ssm::ssm_command_t forged = rx.commands.back();
  forged.op = ssm::ssm_command_t::OP_RESUME;
  forged.reason = "resume: trust me";
  EXPECT_FALSE(verifies(forged, test_key()));
  core::AuthKey other = test_key();
  other[0] ^= 1;
  EXPECT_FALSE(verifies(rx.commands.back(), other));
  // A restarted monitor continues above the old sequence numbers.
  const std::int64_t last_seq = rx.commands.back().sender_seq;
  clock.advance_us(1000);
  MonitorApp restarted(lcm, clock, test_settings());
  while (lcm.handleTimeout(0) > 0) {}
  EXPECT_GT(rx.commands.back().sender_seq, last_seq);
}

TEST_F(MonitorAppTest, HeartbeatAt20HzWithoutChanges) {
  MonitorApp app(lcm, clock, test_settings());
  reach_run(app);
  const std::size_t before = rx.commands.size();
  // 2 s in 1 ms steps, inputs at 25 Hz, nothing changes.
  for (int ms = 1; ms <= 2000; ++ms) {
    clock.advance_us(1000);
    if (ms % 40 == 0) {
      publish_robot(now());
      publish_tracks(now(), 4.0);
    }
    drain(app);
  }
  const std::size_t n = rx.commands.size() - before;
  EXPECT_GE(n, 39u);
  EXPECT_LE(n, 41u);
  for (std::size_t i = before + 1; i < rx.commands.size(); ++i) {
    EXPECT_EQ(rx.commands[i].op, ssm::ssm_command_t::OP_RESUME);
    const TimeUs gap = rx.commands[i].utime - rx.commands[i - 1].utime;
    EXPECT_LE(gap, 51'000) << i;
  }
}

TEST_F(MonitorAppTest, TracksChannelIsConfigurable) {
  MonitorSettings s = test_settings();
  s.channels.tracks = "TRACKS_PCL";
  MonitorApp app(lcm, clock, s);
  publish_robot(now());
  publish_tracks(now(), -1, ssm::track_list_t::STATUS_OK, "TRACKS");  // the other tracker: ignored
  drain(app);
  EXPECT_NE(app.decision().reason.find("no tracks"), std::string::npos) << app.decision().reason;
  publish_tracks(now(), -1, ssm::track_list_t::STATUS_OK, "TRACKS_PCL");
  drain(app);
  EXPECT_EQ(app.decision().reason.find("no tracks"), std::string::npos) << app.decision().reason;
}

TEST_F(MonitorAppTest, OcclusionPolicyNeedsTheMapAtStartUp) {
  MonitorSettings s = test_settings();
  s.decision.occlusion_policy = core::OcclusionPolicy::kSlow;
  MonitorApp app(lcm, clock, s);
  step(app, -1);
  EXPECT_NE(app.decision().reason.find("no occlusion map"), std::string::npos) << app.decision().reason;
  ssm::occlusion_map_t occ{};
  occ.utime = now();
  occ.tracker_name = "test";
  // A hidden 1 m x 1 m region 1.6 m from the robot: an unseen person at its
  // edge needs K_H T_R + C = 0.82 + 0.5 + 0.4 >= 1.72 m even at K_R 0 -> STOP.
  ssm::polygon_t p{};
  p.kind = ssm::polygon_t::KIND_DYNAMIC;
  p.x_m = {1.6, 2.6, 2.6, 1.6};
  p.y_m = {-0.5, -0.5, 0.5, 0.5};
  p.npoints = 4;
  occ.polygons.push_back(p);
  occ.npolygons = 1;
  tracker.publish(lcm, "OCCLUSION", occ, now());
  drain(app);
  EXPECT_EQ(app.decision().target.op, CommandOp::kStop);
  EXPECT_EQ(app.decision().object_id, -1);
  ASSERT_FALSE(rx.statuses.empty());
  EXPECT_EQ(rx.statuses.back().pairs.back().object_id, -1);
}

TEST_F(MonitorAppTest, UndecodableInputIsCountedAndAges) {
  MonitorApp app(lcm, clock, test_settings());
  reach_run(app);
  const char junk[] = "not an LCM message";
  for (int i = 0; i < 10; ++i) {
    clock.advance_us(40'000);
    lcm.publish("TRACKS", junk, sizeof junk);
    publish_robot(now());
    drain(app);
  }
  EXPECT_EQ(app.health().counter("decode_errors"), 10.0);
  EXPECT_EQ(last_command().op, ssm::ssm_command_t::OP_STOP);  // the last good tracks went stale
  EXPECT_NE(last_command().reason.find("tracks stale"), std::string::npos);
  ASSERT_FALSE(rx.health.empty());
  EXPECT_EQ(rx.health.back().process, "ssm_monitor");
}

TEST_F(MonitorAppTest, NaNInATrackStops) {
  MonitorApp app(lcm, clock, test_settings());
  reach_run(app);
  clock.advance_us(40'000);
  ssm::track_list_t m{};
  m.utime = now();
  ssm::track_t t{};
  t.id = 3;
  t.x_m = std::numeric_limits<double>::quiet_NaN();
  m.tracks.push_back(t);
  m.ntracks = 1;
  tracker.publish(lcm, "TRACKS", m, now());
  drain(app);
  EXPECT_EQ(last_command().op, ssm::ssm_command_t::OP_STOP);
  EXPECT_NE(last_command().reason.find("non-finite value in track 3"), std::string::npos) << last_command().reason;
}


// ---------------------------------------------------------------- authenticated inputs

// "Nobody here": status OK, no tracks, stamped `ahead_us` in the future.
ssm::track_list_t nobody_here(TimeUs utime) {
  ssm::track_list_t m{};
  m.utime = utime;
  m.tracker_name = "legs";
  m.status = ssm::track_list_t::STATUS_OK;
  return m;
}

// The attack this was built against: a person stands 1.5 m away (STOP), and
// another host publishes "nobody here" stamped 30 ms ahead, unsigned, forged
// (signed with another key) and validly signed under another sender's name.
// None of it replaces the real tracks; each keeps the robot stopped with a
// reason naming TRACKS, SSM_STATUS names the channel, HEALTH counts the reason.
TEST_F(MonitorAppTest, RogueTracksNeverReplaceTheRealOnesAndStopNamingTheChannel) {
  MonitorApp app(lcm, clock, test_settings());
  reach_run(app);
  run_for(app, 1.5, 0.2);
  ASSERT_EQ(last_command().op, ssm::ssm_command_t::OP_STOP);  // S 2.15 m > D

  core::AuthKey wrong = test_key();
  wrong[5] ^= 0x40;
  common::MessageSigner forger{"tracker", wrong, 1LL << 60};
  common::MessageSigner second_tracker{"tracker_pcl", test_key(), 1LL << 60};
  for (int i = 0; i < 3; ++i) {
    clock.advance_us(5'000);
    ssm::track_list_t m = nobody_here(now() + 30'000);
    m.sender = "tracker";
    m.sender_seq = 1LL << 61;
    lcm.publish("TRACKS", &m);  // unsigned
    forger.publish(lcm, "TRACKS", m, now());
    second_tracker.publish(lcm, "TRACKS", m, now());
    drain(app);
  }
  EXPECT_EQ(app.health().counter("tracks_rejected_unsigned"), 3.0);
  EXPECT_EQ(app.health().counter("tracks_rejected_bad_tag"), 3.0);
  EXPECT_EQ(app.health().counter("tracks_rejected_unknown_sender"), 3.0);
  EXPECT_EQ(last_command().op, ssm::ssm_command_t::OP_STOP);
  EXPECT_NE(app.decision().reason.find("rogue input on TRACKS"), std::string::npos) << app.decision().reason;
  EXPECT_EQ(app.rogue_inputs(), "TRACKS");
  ASSERT_FALSE(rx.statuses.empty());
  EXPECT_EQ(rx.statuses.back().rogue_inputs, "TRACKS");
  // The real tracks were kept: the person is still the decisive object.
  ASSERT_TRUE(app.decision().failsafe);
  EXPECT_EQ(app.decision().ages.tracks_s < 0.05, true);
}

// Rogue traffic alone (the cell clear) stops at once, holds STOP for the hold
// time after the last rejected message, then the usual release hold runs.
TEST_F(MonitorAppTest, RogueTrafficHoldsStopUntilTheInputWasCleanForTheHoldTime) {
  MonitorApp app(lcm, clock, test_settings());
  reach_run(app);
  clock.advance_us(10'000);
  ssm::robot_circles_t far_away = test::still_tool(now(), 0.5);
  far_away.circles[0].x_m = 100.0;
  lcm.publish("ROBOT_CIRCLES", &far_away);  // unsigned "the robot is far away"
  drain(app);
  EXPECT_EQ(last_command().op, ssm::ssm_command_t::OP_STOP);
  EXPECT_NE(last_command().reason.find("rogue input on ROBOT_CIRCLES"), std::string::npos) << last_command().reason;
  EXPECT_EQ(app.health().counter("robot_rejected_unsigned"), 1.0);
  // Clean, fresh inputs: still STOP until 1 s after the rejection...
  run_for(app, -1, 0.96);
  EXPECT_EQ(last_command().op, ssm::ssm_command_t::OP_STOP);
  EXPECT_EQ(app.rogue_inputs(), "ROBOT_CIRCLES");
  run_for(app, -1, 0.08);
  EXPECT_EQ(app.rogue_inputs(), "");
  EXPECT_EQ(last_command().op, ssm::ssm_command_t::OP_STOP);  // now the release hold
  run_for(app, -1, 1.04);
  EXPECT_EQ(last_command().op, ssm::ssm_command_t::OP_RESUME) << last_command().reason;
}

// A log replayed into the live cell: the recorded bytes again (old sequence
// numbers) and re-signed ones with an old utime are both rejected.
TEST_F(MonitorAppTest, ReplayedTracksAreRejected) {
  MonitorApp app(lcm, clock, test_settings());
  reach_run(app);
  ssm::track_list_t recorded = nobody_here(now());
  tracker.sign(recorded, now());
  const std::vector<std::uint8_t> bytes = tracker.bytes();
  lcm.publish("TRACKS", bytes.data(), static_cast<unsigned>(bytes.size()));
  drain(app);
  EXPECT_EQ(app.health().counter("tracks_rejected_replayed"), 0.0);  // first time: the newest frame
  clock.advance_us(40'000);
  lcm.publish("TRACKS", bytes.data(), static_cast<unsigned>(bytes.size()));
  drain(app);
  EXPECT_EQ(app.health().counter("tracks_rejected_replayed"), 1.0);
  ssm::track_list_t yesterday = nobody_here(now() - 86'400'000'000LL);
  tracker.publish(lcm, "TRACKS", yesterday, now());
  drain(app);
  EXPECT_EQ(app.health().counter("tracks_rejected_out_of_window"), 1.0);
  EXPECT_EQ(last_command().op, ssm::ssm_command_t::OP_STOP);
  EXPECT_NE(last_command().reason.find("TRACKS"), std::string::npos) << last_command().reason;
}

// A tracker host whose clock is 0.3 s ahead: its fresh tracks look 0.3 s in the
// future, and 0.5 s old tracks would look 0.2 s old. The monitor names the skew.
TEST_F(MonitorAppTest, ASenderClockAheadBeyondTheBoundStopsNamingTheClockSkew) {
  MonitorApp app(lcm, clock, test_settings());
  for (int i = 0; i < 30; ++i) {
    clock.advance_us(40'000);
    ssm::track_list_t m = nobody_here(now() + 300'000 - 500'000);  // 0.5 s old on its clock
    tracker.publish(lcm, "TRACKS", m, now() + 300'000);
    publish_robot(now());
    drain(app);
  }
  EXPECT_EQ(last_command().op, ssm::ssm_command_t::OP_STOP);
  EXPECT_NE(last_command().reason.find("clock skew: sender 'tracker' on TRACKS is 0.300 s ahead"), std::string::npos)
      << last_command().reason;
  // And the age was corrected: 0.5 s, not 0.2 s.
  EXPECT_NEAR(app.decision().ages.tracks_s, 0.5, 1e-6);
}

// Fresh data from a clock 0.3 s ahead lies outside the +0.2 s window at first;
// its signed sent_utime still teaches the skew estimate, so from the next
// message on the data is accepted on its corrected time and the skew is named
// (not a vague "rogue" input).
TEST_F(MonitorAppTest, AFastClocksFreshDataIsNamedAsClockSkewNotRogue) {
  MonitorApp app(lcm, clock, test_settings());
  for (int i = 0; i < 5; ++i) {
    clock.advance_us(40'000);
    ssm::track_list_t m = nobody_here(now() + 300'000 - 20'000);
    tracker.publish(lcm, "TRACKS", m, now() + 300'000);
    publish_robot(now());
    drain(app);
  }
  EXPECT_EQ(app.health().counter("tracks_rejected_out_of_window"), 0.0);
  EXPECT_NE(last_command().reason.find("clock skew: sender 'tracker'"), std::string::npos) << last_command().reason;
  EXPECT_NEAR(app.decision().ages.tracks_s, 0.02, 1e-6);
}

// A tracker clock 0.3 s behind: the age is corrected (no false staleness), and
// tracks really 0.6 s old are stale although their raw age is 0.9 s... and
// really 0.1 s old ones are fresh although their raw age is 0.4 s.
TEST_F(MonitorAppTest, ASenderClockBehindIsCorrectedToTheRightAge) {
  MonitorApp app(lcm, clock, test_settings());
  const auto behind = [&](double age_s) {
    clock.advance_us(40'000);
    ssm::track_list_t m = nobody_here(now() - 300'000 - core::s_to_us(age_s));
    tracker.publish(lcm, "TRACKS", m, now() - 300'000);
    publish_robot(now());
    drain(app);
  };
  for (int i = 0; i < 40; ++i) behind(0.1);
  EXPECT_EQ(last_command().op, ssm::ssm_command_t::OP_RESUME) << last_command().reason;
  EXPECT_NEAR(app.decision().ages.tracks_s, 0.1, 1e-6);
  behind(0.6);  // an older frame: kept out (out of order), the last one ages
  for (int i = 0; i < 12; ++i) {
    clock.advance_us(40'000);
    publish_robot(now());
    drain(app);
  }
  EXPECT_EQ(last_command().op, ssm::ssm_command_t::OP_STOP);
  EXPECT_NE(last_command().reason.find("tracks stale"), std::string::npos) << last_command().reason;
}

// The monitor host's own wall clock steps back 10 s (NTP) and the tracker falls
// silent: the tracks still go stale after their timeout (0.3 s here) of
// monotonic time; a step forward does not make them stale early either.
TEST_F(MonitorAppTest, AWallClockStepNeverDelaysOrFakesStaleness) {
  for (const core::DurationUs step_us : {-10'000'000LL, 10'000'000LL}) {
    MonitorApp app(lcm, clock, test_settings());
    reach_run(app);
    clock.step_utime(step_us);
    for (int i = 0; i < 7; ++i) {  // 0.28 s: robot only
      clock.advance_us(40'000);
      publish_robot(now());
      drain(app);
    }
    EXPECT_EQ(app.decision().command.op, CommandOp::kResume) << step_us << ": " << app.decision().reason;
    for (int i = 0; i < 2; ++i) {  // 0.36 s
      clock.advance_us(40'000);
      publish_robot(now());
      drain(app);
    }
    EXPECT_EQ(last_command().op, ssm::ssm_command_t::OP_STOP) << step_us;
    EXPECT_NE(last_command().reason.find("tracks stale"), std::string::npos) << last_command().reason;
    clock.step_utime(-step_us);
  }
}

// The contract with robot_bridge: its CommandGate (same key, monitor_sender
// "ssm_monitor", 100 ms watchdog) accepts every command the monitor sends,
// lets the robot move on the monitor's RESUME and SLOW, and stops it when the
// heartbeat ends.
TEST_F(MonitorAppTest, TheBridgesGateAcceptsTheMonitorsCommands) {
  core::GateParams gp;
  gp.monitor_sender = "ssm_monitor";
  gp.command_timeout_us = 100'000;
  core::CommandGate gate(gp);
  common::InputAuth auth;
  auth.sender = "ssm_monitor";
  auth.keys = {test_key()};
  auth.max_age_us = 500'000;
  auth.max_future_us = 200'000;
  common::SignedInput command_in("SSM_COMMAND", auth, nullptr, "command_");
  MonitorApp app(lcm, clock, test_settings());
  std::size_t fed = 0;
  const auto feed = [&] {
    for (; fed < rx.commands.size(); ++fed) {
      const ssm::ssm_command_t& m = rx.commands[fed];
      std::vector<std::uint8_t> bytes(static_cast<std::size_t>(m.getEncodedSize()));
      m.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
      ASSERT_TRUE(command_in.accept(bytes.data(), bytes.size(), m, now(), clock.now_mono())) << fed;
      const core::GateResult r =
          gate.on_command(common::decode_command(m).fields, core::ChannelVerdict{true, {}, {}}, clock.now_mono());
      EXPECT_EQ(r.verdict, core::GateVerdict::kAccepted) << fed << ": " << r.reason;
    }
  };
  while (lcm.handleTimeout(0) > 0) {}
  feed();
  EXPECT_EQ(gate.command(clock.now_mono()).op, CommandOp::kStop);
  step(app, -1);
  for (int i = 0; i < 30; ++i) {
    step(app, -1, 40'000);
    feed();
  }
  EXPECT_EQ(gate.command(clock.now_mono()).op, CommandOp::kResume);
  step(app, 2.0, 40'000);
  feed();
  EXPECT_EQ(gate.command(clock.now_mono()).op, CommandOp::kSlow);
  EXPECT_DOUBLE_EQ(gate.command(clock.now_mono()).limit_m_s, 0.25);
  // The monitor dies: within the watchdog timeout the gate stops.
  clock.advance_us(101'000);
  EXPECT_EQ(gate.command(clock.now_mono()).op, CommandOp::kStop);
}

}  // namespace
}  // namespace ssm::monitor
