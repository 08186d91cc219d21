// The ssm_monitor app's authentication: every command signed with rising
// sequence numbers and accepted by the bridge's gate; rogue, forged,
// replayed and out-of-window inputs rejected, counted and stopping the robot
// with the channel named; a sender's clock skew corrected or named; wall-clock
// steps never fake staleness. Fixture: monitor_app_fixture.hpp.
#include "ssm/common/command_codec.hpp"
#include "ssm/core/safety/command_gate.hpp"
#include "monitor_app_fixture.hpp"

namespace ssm::monitor::apptest {
namespace {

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
}  // namespace ssm::monitor::apptest
