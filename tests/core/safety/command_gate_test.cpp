#include "ssm/core/safety/command_gate.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ssm::core {
namespace {

constexpr TimeUs kT0 = 1'700'000'000'000'000;
constexpr DurationUs kMs = 1000;

// The gate gets the channel verifier's verdict: these tests run the real
// core::ChannelVerifier (the one common::SignedInput wraps) on the trailer of
// each command, with the tag check's outcome given directly (computing tags
// over LCM bytes is message_auth_test's and the bridge tests' business).
// Window: 0.5 s old, 0.2 s ahead. One timeline for utime and the monotonic
// clock unless a test steps the wall clock.
struct Script {
  ChannelVerifier verifier{ChannelPolicy{"SSM_COMMAND", "ssm_monitor", 500 * kMs, 200 * kMs}};
  CommandGate gate{GateParams{"ssm_monitor", 100 * kMs, 1000 * kMs}};
  std::int64_t seq = 0;
  DurationUs wall_step_us = 0;  // now_utime = now_mono + wall_step_us

  static CommandFields fields(TimeUs t, std::int64_t seq, CommandOp op, double limit = 0.0,
                              std::string sender = "ssm_monitor") {
    CommandFields c;
    c.utime = t;
    c.seq = seq;
    c.sender = std::move(sender);
    c.op = op;
    c.speed_limit_m_s = limit;
    c.reason = "test";
    return c;
  }
  // The command `c` arriving at monotonic time `now` with tag outcome `tag`.
  GateResult arrive(const CommandFields& c, TagCheck tag, TimeUs now) {
    const ChannelVerdict v = verifier.check(Envelope{c.sender, c.seq, c.utime, tag}, now + wall_step_us, now);
    return gate.on_command(c, v, now);
  }
  // Signed by the monitor, decided now on the (possibly stepped) wall clock.
  GateResult signed_cmd(TimeUs t, CommandOp op, double limit = 0.0) {
    return arrive(fields(t + wall_step_us, ++seq, op, limit), TagCheck::kValid, t);
  }
  GateResult unsigned_cmd(TimeUs t, CommandOp op, double limit = 0.0, std::string sender = "ssm_monitor") {
    return arrive(fields(t + wall_step_us, ++seq, op, limit, std::move(sender)), TagCheck::kUnsigned, t);
  }
};

TEST(CommandGate, StopsAtStartUpUntilTheFirstValidMonitorCommand) {
  Script s;
  const RobotCommand c = s.gate.command(kT0);
  EXPECT_EQ(c.op, CommandOp::kStop);
  EXPECT_EQ(c.source, RobotCommand::Source::kStartup);
  EXPECT_NE(c.reason.find("ssm_monitor"), std::string::npos);
  EXPECT_FALSE(s.gate.next_change_us(kT0));
  EXPECT_FALSE(s.gate.last_accepted_mono());
  EXPECT_EQ(s.signed_cmd(kT0 + 5 * kMs, CommandOp::kResume).verdict, GateVerdict::kAccepted);
  EXPECT_EQ(s.gate.command(kT0 + 5 * kMs).op, CommandOp::kResume);
  EXPECT_EQ(s.gate.command(kT0 + 5 * kMs).source, RobotCommand::Source::kMonitor);
}

TEST(CommandGate, UnsignedResumeIsIgnoredSignedResumeIsObeyed) {
  Script s;
  GateResult r = s.unsigned_cmd(kT0, CommandOp::kResume);
  EXPECT_EQ(r.verdict, GateVerdict::kRejected);
  EXPECT_EQ(r.reason, "unsigned");
  EXPECT_EQ(s.gate.command(kT0).op, CommandOp::kStop);
  // A tag made with another key, or a message altered in transit: no key matches.
  r = s.arrive(Script::fields(kT0 + kMs, 50, CommandOp::kResume), TagCheck::kInvalid, kT0 + kMs);
  EXPECT_EQ(r.verdict, GateVerdict::kRejected);
  EXPECT_EQ(r.reason, "bad_tag");
  r = s.arrive(Script::fields(kT0 + 2 * kMs, 51, CommandOp::kSlow, 2.0), TagCheck::kInvalid, kT0 + 2 * kMs);
  EXPECT_EQ(r.verdict, GateVerdict::kRejected);
  EXPECT_EQ(r.reason, "bad_tag");
  EXPECT_EQ(s.gate.command(kT0 + 2 * kMs).op, CommandOp::kStop);
  EXPECT_EQ(s.signed_cmd(kT0 + 3 * kMs, CommandOp::kResume).verdict, GateVerdict::kAccepted);
  EXPECT_EQ(s.gate.command(kT0 + 3 * kMs).op, CommandOp::kResume);
}

TEST(CommandGate, ReplayedAndStaleCommandsAreRejected) {
  Script s;
  const CommandFields c = Script::fields(kT0, 7, CommandOp::kResume);
  EXPECT_EQ(s.arrive(c, TagCheck::kValid, kT0).verdict, GateVerdict::kAccepted);
  // Monitor stops; an attacker replays the recorded RESUME.
  EXPECT_EQ(s.arrive(Script::fields(kT0 + 10 * kMs, 8, CommandOp::kStop), TagCheck::kValid, kT0 + 10 * kMs).verdict,
            GateVerdict::kAccepted);
  const GateResult r = s.arrive(c, TagCheck::kValid, kT0 + 20 * kMs);
  EXPECT_EQ(r.verdict, GateVerdict::kRejected);
  EXPECT_EQ(r.reason, "replayed");
  EXPECT_EQ(s.gate.command(kT0 + 20 * kMs).op, CommandOp::kStop);
  // A correctly signed RESUME made 0.6 s ago (window 0.5 s), or 0.48 s ahead
  // (bound 0.2 s): outside the window.
  const CommandFields old = Script::fields(kT0 - 580 * kMs, 9, CommandOp::kResume);
  EXPECT_EQ(s.arrive(old, TagCheck::kValid, kT0 + 20 * kMs).reason, "out_of_window");
  const CommandFields future = Script::fields(kT0 + 500 * kMs, 10, CommandOp::kResume);
  EXPECT_EQ(s.arrive(future, TagCheck::kValid, kT0 + 20 * kMs).reason, "out_of_window");
  EXPECT_EQ(s.gate.command(kT0 + 20 * kMs).op, CommandOp::kStop);
}

TEST(CommandGate, SignedResumeFromAnotherSenderIsRejected) {
  Script s;
  const CommandFields c = Script::fields(kT0, 1, CommandOp::kResume, 0, "operator");
  EXPECT_EQ(s.arrive(c, TagCheck::kValid, kT0).reason, "unknown_sender");
  EXPECT_EQ(s.gate.command(kT0).op, CommandOp::kStop);
}

TEST(CommandGate, StopFromAnyoneIsObeyedAndHeldThenExpires) {
  Script s;
  s.signed_cmd(kT0, CommandOp::kResume);
  const GateResult r = s.unsigned_cmd(kT0 + 10 * kMs, CommandOp::kStop, 0, "operator");
  EXPECT_EQ(r.verdict, GateVerdict::kRestriction);
  EXPECT_EQ(r.reason, "unsigned");
  RobotCommand c = s.gate.command(kT0 + 10 * kMs);
  EXPECT_EQ(c.op, CommandOp::kStop);
  EXPECT_EQ(c.source, RobotCommand::Source::kRestriction);
  EXPECT_EQ(c.reason, "operator (unsigned): test");
  // The monitor's heartbeat RESUMEs do not lift it, nor does the operator.
  for (int k = 1; k < 20; ++k) s.signed_cmd(kT0 + 10 * kMs + k * 50 * kMs, CommandOp::kResume);
  EXPECT_EQ(s.unsigned_cmd(kT0 + 500 * kMs, CommandOp::kResume, 0, "operator").verdict, GateVerdict::kRejected);
  EXPECT_EQ(s.gate.command(kT0 + 1009 * kMs).op, CommandOp::kStop);
  EXPECT_EQ(s.gate.next_change_us(kT0 + 1000 * kMs), kT0 + 1010 * kMs);
  // Held 1 s after the operator's last STOP.
  EXPECT_EQ(s.gate.command(kT0 + 1010 * kMs).op, CommandOp::kResume);
  // A STOP that claims to be the monitor's but is replayed is still a STOP.
  const CommandFields stop = Script::fields(kT0 + 1000 * kMs, 1, CommandOp::kStop);
  const GateResult replayed = s.arrive(stop, TagCheck::kValid, kT0 + 1000 * kMs);
  EXPECT_EQ(replayed.verdict, GateVerdict::kRestriction);
  EXPECT_EQ(replayed.reason, "replayed");
  EXPECT_EQ(s.gate.command(kT0 + 1000 * kMs).op, CommandOp::kStop);
}

TEST(CommandGate, LowerLimitFromAnyoneRestrictsHigherIsRejected) {
  Script s;
  s.signed_cmd(kT0, CommandOp::kSlow, 0.5);
  EXPECT_EQ(s.gate.command(kT0).op, CommandOp::kSlow);
  EXPECT_DOUBLE_EQ(s.gate.command(kT0).limit_m_s, 0.5);
  EXPECT_EQ(s.unsigned_cmd(kT0 + kMs, CommandOp::kSlow, 0.8, "x").verdict, GateVerdict::kRejected);
  EXPECT_DOUBLE_EQ(s.gate.command(kT0 + kMs).limit_m_s, 0.5);
  EXPECT_EQ(s.unsigned_cmd(kT0 + 2 * kMs, CommandOp::kSlow, 0.2, "x").verdict, GateVerdict::kRestriction);
  EXPECT_DOUBLE_EQ(s.gate.command(kT0 + 2 * kMs).limit_m_s, 0.2);
  // The monitor raises to RESUME: the restriction still caps at 0.2.
  s.signed_cmd(kT0 + 50 * kMs, CommandOp::kResume);
  EXPECT_EQ(s.gate.command(kT0 + 50 * kMs).op, CommandOp::kSlow);
  EXPECT_DOUBLE_EQ(s.gate.command(kT0 + 50 * kMs).limit_m_s, 0.2);
  // The monitor's own signed raise from 0.5 to 1.0 is obeyed once the cap is gone.
  s.signed_cmd(kT0 + 100 * kMs, CommandOp::kSlow, 1.0);
  for (int k = 1; k <= 20; ++k) s.signed_cmd(kT0 + 100 * kMs + k * 50 * kMs, CommandOp::kSlow, 1.0);
  EXPECT_DOUBLE_EQ(s.gate.command(kT0 + 1100 * kMs).limit_m_s, 1.0);
}

TEST(CommandGate, InvalidSlowLimitMeansStop) {
  Script s;
  s.signed_cmd(kT0, CommandOp::kResume);
  EXPECT_EQ(s.signed_cmd(kT0 + kMs, CommandOp::kSlow, NAN).verdict, GateVerdict::kAccepted);
  EXPECT_EQ(s.gate.command(kT0 + kMs).op, CommandOp::kStop);
  EXPECT_NE(s.gate.command(kT0 + kMs).reason.find("invalid limit"), std::string::npos);
  s.signed_cmd(kT0 + 2 * kMs, CommandOp::kResume);
  EXPECT_EQ(s.unsigned_cmd(kT0 + 3 * kMs, CommandOp::kSlow, -1.0, "x").verdict, GateVerdict::kRestriction);
  EXPECT_EQ(s.gate.command(kT0 + 3 * kMs).op, CommandOp::kStop);
}

TEST(CommandGate, WatchdogStopsAfterTheTimeoutAndRecoversOnTheNextValidCommand) {
  Script s;
  s.signed_cmd(kT0, CommandOp::kResume);
  EXPECT_EQ(s.gate.next_change_us(kT0), kT0 + 100 * kMs + 1);
  // Unsigned or bad commands do not feed the watchdog.
  for (int k = 1; k <= 9; ++k) s.unsigned_cmd(kT0 + k * 10 * kMs, CommandOp::kResume);
  EXPECT_EQ(s.gate.command(kT0 + 100 * kMs).op, CommandOp::kResume);  // exactly the timeout: still valid
  const RobotCommand c = s.gate.command(kT0 + 100 * kMs + 1);
  EXPECT_EQ(c.op, CommandOp::kStop);
  EXPECT_EQ(c.source, RobotCommand::Source::kWatchdog);
  EXPECT_EQ(c.reason, "watchdog: no valid command from ssm_monitor for 100 ms (timeout 100 ms)");
  EXPECT_FALSE(s.gate.next_change_us(kT0 + 100 * kMs + 1));
  EXPECT_EQ(s.signed_cmd(kT0 + 300 * kMs, CommandOp::kResume).verdict, GateVerdict::kAccepted);
  EXPECT_EQ(s.gate.command(kT0 + 300 * kMs).op, CommandOp::kResume);
}

TEST(CommandGate, HeartbeatsAt20HzKeepTheRobotMoving) {
  Script s;
  for (int k = 0; k < 100; ++k) {
    s.signed_cmd(kT0 + k * 50 * kMs, CommandOp::kResume);
    EXPECT_EQ(s.gate.command(kT0 + k * 50 * kMs + 49 * kMs).op, CommandOp::kResume);
  }
}

TEST(CommandGate, RequireFreshCommandStopsUntilTheNextValidOne) {
  Script s;
  s.signed_cmd(kT0, CommandOp::kResume);
  s.gate.require_fresh_command("reconnected to the controller");
  EXPECT_EQ(s.gate.command(kT0 + kMs).op, CommandOp::kStop);
  EXPECT_EQ(s.gate.command(kT0 + kMs).reason, "reconnected to the controller");
  s.signed_cmd(kT0 + 2 * kMs, CommandOp::kResume);
  EXPECT_EQ(s.gate.command(kT0 + 2 * kMs).op, CommandOp::kResume);
}

TEST(CommandGate, FloodOfInventedSendersStaysBoundedAndStopped) {
  Script s;
  s.signed_cmd(kT0, CommandOp::kResume);
  for (int k = 0; k < 2000; ++k) s.unsigned_cmd(kT0 + k, CommandOp::kStop, 0, "s" + std::to_string(k));
  EXPECT_EQ(s.gate.command(kT0 + 2000).op, CommandOp::kStop);
}

// The watchdog and the holds run on the monotonic arrival times: the bridge's
// wall clock stepping 10 s back or forward (NTP) changes nothing.
TEST(CommandGate, WallClockStepsMoveNeitherTheWatchdogNorTheHold) {
  for (const DurationUs step : {-10'000 * kMs, 10'000 * kMs}) {
    Script s;
    s.signed_cmd(kT0, CommandOp::kResume);
    s.unsigned_cmd(kT0 + 10 * kMs, CommandOp::kSlow, 0.2, "operator");  // held until kT0 + 1010 ms
    s.wall_step_us = step;  // both hosts' wall clocks step (the monitor's stamps follow)
    EXPECT_EQ(s.signed_cmd(kT0 + 50 * kMs, CommandOp::kResume).verdict, GateVerdict::kAccepted) << step;
    EXPECT_EQ(s.gate.command(kT0 + 150 * kMs).op, CommandOp::kSlow) << step;
    EXPECT_EQ(s.gate.command(kT0 + 150 * kMs + 1).op, CommandOp::kStop) << step;
    EXPECT_EQ(s.gate.command(kT0 + 150 * kMs + 1).source, RobotCommand::Source::kWatchdog) << step;
    EXPECT_EQ(s.gate.last_accepted_mono(), kT0 + 50 * kMs) << step;
    // The restriction still ends 1 s after the operator's SLOW, not 10 s off.
    for (int k = 4; k <= 20; ++k) s.signed_cmd(kT0 + k * 50 * kMs, CommandOp::kResume);
    EXPECT_EQ(s.gate.command(kT0 + 1009 * kMs).op, CommandOp::kSlow) << step;
    EXPECT_EQ(s.gate.command(kT0 + 1010 * kMs).op, CommandOp::kResume) << step;
  }
}

}  // namespace
}  // namespace ssm::core
