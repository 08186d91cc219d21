// The ssm_monitor app: decisions on every input and on the timer, the
// command on every change and as a heartbeat, status, staleness, bad input.
// Fixture and worked-example numbers: monitor_app_fixture.hpp.
#include <limits>

#include "ssm_monitor/lcm_convert.hpp"
#include "monitor_app_fixture.hpp"

namespace ssm::monitor::apptest {
namespace {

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

}  // namespace
}  // namespace ssm::monitor::apptest
