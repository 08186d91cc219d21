#include "ssm/core/devices/controller_session.hpp"
#include "devices/session_test_util.hpp"

#include <gtest/gtest.h>

namespace ssm::core {
namespace {

namespace rl = robot_line;
using Session = ControllerSession;
using Source = RobotCommand::Source;

constexpr TimeUs kT0 = 10'000'000;  // monotonic
constexpr DurationUs kMs = 1000;

ControllerSessionConfig config() {
  ControllerSessionConfig c;
  c.controller = "10.0.0.2:30002";
  c.monitor_sender = "ssm_monitor";
  c.robot_name = "rail7";
  c.njoints = 7;
  // Defaults: heartbeat 50 ms, ACK timeout 100 ms, controller timeout 500 ms,
  // reconnect 100 ms .. 2 s.
  return c;
}

RobotCommand cmd(CommandOp op, Source source, std::string reason, double limit = 0.0) {
  return RobotCommand{op, limit, source, std::move(reason)};
}
const RobotCommand kStartupStop = cmd(CommandOp::kStop, Source::kStartup, "startup");
const RobotCommand kResume = cmd(CommandOp::kResume, Source::kMonitor, "monitor");
const RobotCommand kWatchdogStop = cmd(CommandOp::kStop, Source::kWatchdog, "watchdog: no valid command for 101 ms");

rl::State state(std::int64_t seq, double time_s, double speed = 0.5, double override = 1.0,
                rl::Motion motion = rl::Motion::kRunning, int njoints = 7) {
  rl::State s;
  s.seq = seq;
  s.time_s = time_s;
  s.tcp_xyz_m = {-0.5, 0.0, 1.37};
  s.tcp_rpy_rad = {3.0, 0.0, 0.0};
  s.joints.assign(static_cast<std::size_t>(njoints), 0.25);
  s.shoulder = 1;
  s.elbow = 1;
  s.speed_m_s = speed;
  s.override = override;
  s.motion = motion;
  return s;
}

// The lines sent, without '\n'.
std::vector<std::string> lines(const Session::Actions& actions) {
  std::vector<std::string> out;
  for (const auto& s : test::actions_of<Session::SendLine>(actions)) out.push_back(s.text.substr(0, s.text.size() - 1));
  return out;
}
std::vector<std::string> logs(const Session::Actions& actions) {
  std::vector<std::string> out;
  for (const auto& l : test::actions_of<Session::Log>(actions)) out.push_back(l.text);
  return out;
}
using Lines = std::vector<std::string>;

// One session on the monotonic timeline `now`, with the gate's command in force `command`.
class ControllerSessionTest : public ::testing::Test {
 protected:
  Session::Actions tick() { return s.tick(now, command); }
  Session::Actions line(const std::string& l) { return s.on_line(l, now); }
  Session::Actions ack(std::int64_t seq) { return line("ACK " + std::to_string(seq) + " OK"); }
  // tick -> Connect -> connected (STOP 1); then the ACK of STOP 1.
  void connect() {
    ASSERT_EQ(test::actions_of<Session::Connect>(tick()).size(), 1u);
    ASSERT_EQ(lines(s.on_connected(now)), Lines{"STOP 1"});
    ack(1);
  }
  // ... then HELLO and a tick (which sends the command in force unless it is STOP).
  Session::Actions ready() {
    connect();
    EXPECT_TRUE(lines(line("HELLO 1 rail7 7")).empty());
    EXPECT_EQ(s.link(), Session::Link::kReady);
    return tick();
  }
  HealthVerdict health(const std::optional<std::string>& skew = std::nullopt) const {
    return controller_health(s, command, skew);
  }

  Session s{config()};
  TimeUs now = kT0;
  RobotCommand command = kStartupStop;
};

TEST_F(ControllerSessionTest, ConnectsSendsStopFirstAndTheCommandInForceAfterHello) {
  EXPECT_EQ(s.link(), Session::Link::kWaiting);
  auto a = tick();
  ASSERT_EQ(a.size(), 1u);
  EXPECT_TRUE(std::holds_alternative<Session::Connect>(a[0]));
  EXPECT_EQ(s.link(), Session::Link::kConnecting);

  now += kMs;
  a = s.on_connected(now);
  EXPECT_EQ(s.link(), Session::Link::kAwaitingHello);
  EXPECT_EQ(logs(a), Lines{"connected to the controller at 10.0.0.2:30002"});
  ASSERT_EQ(test::actions_of<Session::RequireFreshCommand>(a).size(), 1u);
  EXPECT_EQ(test::actions_of<Session::RequireFreshCommand>(a)[0].reason,
            "connected to the controller: STOP until the next valid command from ssm_monitor");
  EXPECT_EQ(lines(a), Lines{"STOP 1"});
  EXPECT_EQ(s.counter("connects"), 1u);
  EXPECT_EQ(s.counter("commands_sent"), 1u);

  // The monitor's RESUME before HELLO: the controller gets nothing but STOP.
  command = kResume;
  EXPECT_TRUE(lines(tick()).empty());
  EXPECT_EQ(health().level, HealthLevel::kError);
  EXPECT_EQ(health().text, "controller awaiting_hello: connected, awaiting HELLO");

  a = line("HELLO 1 rail7 7");
  EXPECT_EQ(logs(a), Lines{"controller HELLO: robot 'rail7', 7 joints"});
  EXPECT_TRUE(lines(a).empty());
  EXPECT_EQ(s.link(), Session::Link::kReady);
  EXPECT_EQ(lines(tick()), Lines{"RESUME 2"});
  ASSERT_TRUE(s.sent_command());
  EXPECT_EQ(s.sent_command()->op, CommandOp::kResume);
  EXPECT_EQ(s.counter("commands_sent"), 2u);
  EXPECT_EQ(s.counter("lines_sent"), 2u);
  // Sent once: the same command again is not repeated.
  EXPECT_TRUE(lines(tick()).empty());
  EXPECT_EQ(health().level, HealthLevel::kOk);
  EXPECT_EQ(health().text, "RESUME (monitor)");
}

TEST_F(ControllerSessionTest, EveryNewConnectionStaysStoppedUntilTheMonitorSpeaks) {
  command = kResume;
  EXPECT_EQ(lines(ready()), Lines{"RESUME 2"});
  // The controller drops the connection: reconnect after the minimum backoff
  // (HELLO reset it), seq from 1 again, STOP first and the gate told to wait.
  auto a = s.on_disconnected("10.0.0.2:30002: closed by the peer", now);
  EXPECT_EQ(test::actions_of<Session::Disconnect>(a).size(), 1u);
  EXPECT_EQ(logs(a), Lines{"controller connection lost: 10.0.0.2:30002: closed by the peer; reconnecting in 100 ms"});
  EXPECT_EQ(s.counter("disconnects"), 1u);
  EXPECT_FALSE(s.sent_command());
  now += 99 * kMs;
  EXPECT_TRUE(tick().empty());
  now += kMs;
  EXPECT_EQ(test::actions_of<Session::Connect>(tick()).size(), 1u);
  a = s.on_connected(now);
  EXPECT_EQ(test::actions_of<Session::RequireFreshCommand>(a).size(), 1u);
  EXPECT_EQ(lines(a), Lines{"STOP 1"});
  // The gate now says STOP (start-up) until the monitor's next command.
  command = kStartupStop;
  ack(1);
  line("HELLO 1 rail7 7");
  EXPECT_TRUE(lines(tick()).empty()) << "STOP is already in force at the controller";
  EXPECT_EQ(health().level, HealthLevel::kWarn);
  EXPECT_EQ(health().text, "STOP (startup)");
  command = kResume;
  EXPECT_EQ(lines(tick()), Lines{"RESUME 2"});
}

TEST_F(ControllerSessionTest, StateIsPublishedWithItsSampleTimeOnTheMonotonicClock) {
  ready();
  EXPECT_FALSE(s.controller_offset_us());
  now = kT0 + 2 * kMs;
  const rl::State first = state(1, 500.0);
  auto a = line(rl::format(first));
  auto p = test::actions_of<Session::PublishState>(a);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].state, first);
  EXPECT_EQ(p[0].controller_us, 500'000'000);
  EXPECT_EQ(p[0].sampled_mono_us, kT0 + 2 * kMs);  // the first sample defines the offset
  EXPECT_EQ(p[0].last_ack_seq, 1);                 // STOP 1 was acknowledged
  EXPECT_EQ(s.controller_offset_us(), kT0 + 2 * kMs - 500'000'000);
  EXPECT_EQ(s.last_state_mono(), kT0 + 2 * kMs);

  // 8 ms later on the controller, 3 ms more delay on the way: the stamp is
  // the sample time, not the arrival (the offset may drift up by 100 ppm of
  // 8 ms = 0.8 -> 1 µs).
  now = kT0 + 13 * kMs;
  p = test::actions_of<Session::PublishState>(line(rl::format(state(2, 500.008))));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].sampled_mono_us, kT0 + 10 * kMs + 1);
  EXPECT_EQ(s.counter("states"), 2u);
  EXPECT_EQ(s.counter("state_seq_gaps"), 0u);

  // A gap in seq is counted; the state is still published.
  EXPECT_EQ(test::actions_of<Session::PublishState>(line(rl::format(state(4, 500.016)))).size(), 1u);
  EXPECT_EQ(s.counter("state_seq_gaps"), 1u);
  // The controller's clock restarts: the estimate starts afresh at the arrival.
  now = kT0 + 30 * kMs;
  p = test::actions_of<Session::PublishState>(line(rl::format(state(5, 3.0))));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].sampled_mono_us, kT0 + 30 * kMs);
  EXPECT_EQ(s.counter("controller_clock_resets"), 1u);
  // A STATE with another joint count than the model's is dropped.
  a = line(rl::format(state(6, 3.008, 0.5, 1.0, rl::Motion::kRunning, 6)));
  EXPECT_TRUE(test::actions_of<Session::PublishState>(a).empty());
  EXPECT_EQ(logs(a), Lines{"STATE 6 has 6 joints, the model 7: dropped"});
  EXPECT_EQ(s.counter("protocol_errors"), 1u);
  EXPECT_EQ(s.counter("states"), 4u);
}

TEST_F(ControllerSessionTest, MalformedLinesAreCountedAndDropped) {
  ready();
  const std::vector<std::string> bad = {
      "GARBAGE 1 2 3\n",
      "STATE 1 nan\n",
      "STATE x 1 2 3\n",
      "STATE 1 500.0 0 0 1.37 3.14 0 0 7 0 0 0 0 0 0\n",  // too few tokens
      std::string("\x01\x02\xff\xfe binary\n"),
      "ACK\n",
      "HELLO one two three\n",
      "STATE 1 500.0 0 0 1.37 3.14 0 0 999999999999 0\n",  // huge count
  };
  for (const auto& b : bad) {
    const auto a = s.on_bytes(b, now);
    EXPECT_TRUE(test::actions_of<Session::PublishState>(a).empty()) << b;
    EXPECT_TRUE(test::actions_of<Session::Disconnect>(a).empty()) << b;
  }
  EXPECT_EQ(s.counter("parse_errors"), 8u);
  // Over-long: discarded up to its '\n', counted as such.
  auto a = s.on_bytes(std::string(3000, 'A') + "\n", now);
  EXPECT_EQ(logs(a), Lines{"controller line longer than 1024 bytes dropped"});
  EXPECT_EQ(test::actions_of<Session::Log>(a)[0].key, "oversize");
  EXPECT_EQ(s.counter("parse_errors"), 9u);
  EXPECT_EQ(s.counter("oversize_lines"), 1u);
  // A line split across two reads is one line.
  const std::string good = rl::format(state(1, 500.0));
  EXPECT_TRUE(s.on_bytes(good.substr(0, 20), now).empty());
  const auto p = test::actions_of<Session::PublishState>(s.on_bytes(good.substr(20), now));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].state, state(1, 500.0));
  EXPECT_EQ(s.link(), Session::Link::kReady);
  EXPECT_EQ(s.counter("parse_errors"), 9u);
  EXPECT_EQ(s.counter("protocol_errors"), 0u);
}

TEST_F(ControllerSessionTest, WrongJointCountClosesAndKeepsTheRobotStopped) {
  connect();
  command = kResume;
  const std::string why = "controller robot 'other' has 6 joints, the model 'rail7' 7";
  auto a = line("HELLO 1 other 6");
  EXPECT_EQ(logs(a), (Lines{why + ": closing", "controller connection lost: " + why + "; reconnecting in 100 ms"}));
  ASSERT_EQ(test::actions_of<Session::Disconnect>(a).size(), 1u);
  EXPECT_EQ(test::actions_of<Session::Disconnect>(a)[0].reason, why);
  EXPECT_TRUE(lines(a).empty());
  EXPECT_EQ(s.link(), Session::Link::kWaiting);
  EXPECT_EQ(s.counter("protocol_errors"), 1u);
  EXPECT_TRUE(lines(tick()).empty());
  EXPECT_EQ(health().level, HealthLevel::kError);
  EXPECT_EQ(health().text, "controller waiting: " + why);
  // Lines that were already read after it are not acted on.
  EXPECT_TRUE(line("HELLO 1 rail7 7").empty());
  EXPECT_EQ(s.link(), Session::Link::kWaiting);

  // Another protocol version closes too.
  now += 100 * kMs;
  connect();
  a = line("HELLO 2 rail7 7");
  ASSERT_EQ(test::actions_of<Session::Disconnect>(a).size(), 1u);
  EXPECT_EQ(test::actions_of<Session::Disconnect>(a)[0].reason, "unsupported protocol version 2");
  EXPECT_EQ(s.counter("protocol_errors"), 2u);
  // The right controller: ready, the fault is forgotten.
  now += 200 * kMs;
  EXPECT_EQ(lines(ready()), Lines{"RESUME 2"});
  EXPECT_EQ(s.controller_error(), "");
  EXPECT_EQ(health().level, HealthLevel::kOk);
}

TEST_F(ControllerSessionTest, TheWatchdogsStopIsSentEvenWhenStopIsInForce) {
  command = kResume;
  EXPECT_EQ(lines(ready()), Lines{"RESUME 2"});
  ack(2);
  // The gate's watchdog tripped (the monitor fell silent): STOP at once.
  now += 10 * kMs;
  command = kWatchdogStop;
  auto a = tick();
  EXPECT_EQ(lines(a), Lines{"STOP 3"});
  EXPECT_EQ(logs(a), (Lines{"STOP: watchdog: no valid command for 101 ms",
                            "command in force: STOP (watchdog: no valid command for 101 ms)"}));
  EXPECT_EQ(s.counter("watchdog_trips"), 1u);
  EXPECT_EQ(health().level, HealthLevel::kWarn);
  EXPECT_TRUE(lines(tick()).empty()) << "one trip, one STOP";
  EXPECT_EQ(s.counter("watchdog_trips"), 1u);
  // An operator's STOP is in force, then the watchdog trips again: sent again.
  ack(3);
  command = cmd(CommandOp::kStop, Source::kRestriction, "operator");
  EXPECT_TRUE(lines(tick()).empty());
  command = kWatchdogStop;
  EXPECT_EQ(lines(tick()), Lines{"STOP 4"});
  EXPECT_EQ(s.counter("watchdog_trips"), 2u);
  // The monitor's next command lets it move.
  command = kResume;
  EXPECT_EQ(lines(tick()), Lines{"RESUME 5"});
}

TEST_F(ControllerSessionTest, AfterItsOwnStallTheCommandInForceIsSentAgain) {
  command = kResume;
  EXPECT_EQ(lines(ready()), Lines{"RESUME 2"});
  ack(2);
  now = kT0 + 50 * kMs;
  EXPECT_EQ(lines(tick()), Lines{"HB 3"});
  ack(3);
  // The caller stalled 200 ms (> 3 heartbeat periods): the controller's
  // watchdog may have stopped the robot, which then waits for a new RESUME.
  now = kT0 + 250 * kMs;
  auto a = tick();
  EXPECT_EQ(lines(a), (Lines{"RESUME 4", "HB 5"}));
  EXPECT_EQ(logs(a), Lines{"no line sent to the controller for 200 ms: re-sending the command in force"});
  EXPECT_EQ(s.counter("stall_resends"), 1u);
  ack(4);
  ack(5);
  // Heartbeats start afresh from now (no burst of the missed ones).
  now = kT0 + 299 * kMs;
  EXPECT_TRUE(tick().empty());
  now = kT0 + 300 * kMs;
  EXPECT_EQ(lines(tick()), Lines{"HB 6"});
  ack(6);
  now = kT0 + 350 * kMs;
  EXPECT_EQ(lines(tick()), Lines{"HB 7"});
  EXPECT_EQ(s.counter("stall_resends"), 1u);
  EXPECT_EQ(s.counter("command_resends"), 0u);
}

TEST_F(ControllerSessionTest, SlowIsForwardedAsACapAndTheOverrideChecked) {
  command = cmd(CommandOp::kSlow, Source::kMonitor, "monitor", 0.25);
  EXPECT_EQ(lines(ready()), Lines{"SLOW 2 0.25"});
  // Not acknowledged yet: the controller may not have it, nothing to check.
  line(rl::format(state(1, 500.0, 0.5, 0.8, rl::Motion::kSlow)));
  EXPECT_EQ(s.counter("override_violations"), 0u);
  ack(2);
  // Program at 0.5 m/s: override min(1, 0.25 / 0.5) = 0.5 is right.
  line(rl::format(state(2, 500.008, 0.5, 0.5, rl::Motion::kSlow)));
  // A program at 0.2 m/s is not slowed further: min(1, 1.25) = 1 is right too.
  line(rl::format(state(3, 500.016, 0.2, 1.0, rl::Motion::kRunning)));
  // Braking to a stop (PAUSED) is not checked.
  line(rl::format(state(4, 500.024, 0.5, 0.8, rl::Motion::kPaused)));
  EXPECT_EQ(s.counter("override_violations"), 0u);
  // A controller that ignores the cap (or scales some other way) is reported.
  const auto a = line(rl::format(state(5, 500.032, 0.5, 0.8, rl::Motion::kSlow)));
  EXPECT_EQ(test::actions_of<Session::PublishState>(a).size(), 1u) << "published all the same";
  EXPECT_EQ(logs(a), Lines{"controller override 0.8 exceeds the cap min(1, 0.25 / 0.5)"});
  EXPECT_EQ(s.counter("override_violations"), 1u);
  // A new limit is sent when it changes.
  command = cmd(CommandOp::kSlow, Source::kRestriction, "operator", 0.1);
  EXPECT_EQ(lines(tick()), Lines{"SLOW 3 0.1"});
}

TEST_F(ControllerSessionTest, AMissingAckOfTheCommandInForceMakesItBeSentAgain) {
  command = kResume;
  EXPECT_EQ(lines(ready()), Lines{"RESUME 2"});  // at kT0, never acknowledged
  now = kT0 + 50 * kMs;
  EXPECT_EQ(lines(tick()), Lines{"HB 3"});
  ack(3);
  // Exactly at the ACK timeout the ACK is not yet missing.
  now = kT0 + 100 * kMs;
  EXPECT_EQ(lines(tick()), Lines{"HB 4"});
  ack(4);
  EXPECT_EQ(s.acks_pending(), 1u);
  EXPECT_EQ(s.next_deadline_us(), kT0 + 100 * kMs + 1);
  now = kT0 + 100 * kMs + 1;
  auto a = tick();
  EXPECT_EQ(lines(a), Lines{"RESUME 5"});
  EXPECT_EQ(logs(a), Lines{"no ACK within 100 ms for RESUME 2"});
  EXPECT_EQ(test::actions_of<Session::Log>(a)[0].key, "ack_missing");
  EXPECT_EQ(s.counter("acks_missing"), 1u);
  EXPECT_EQ(s.counter("command_resends"), 1u);
  // The late ACK, the re-sent line's, and one for a line acknowledged already.
  ack(2);
  ack(5);
  a = ack(2);
  EXPECT_EQ(logs(a), Lines{"ACK for seq 2 that was not sent or already acknowledged"});
  EXPECT_EQ(s.counter("acks_late"), 1u);
  EXPECT_EQ(s.counter("acks_ok"), 4u);  // STOP 1, HB 3, HB 4, RESUME 5
  EXPECT_EQ(s.counter("acks_unknown"), 1u);
  EXPECT_EQ(s.counter("protocol_errors"), 1u);
  EXPECT_EQ(s.last_ack_latency_us(), 0);
  // A heartbeat's missing ACK is counted, nothing is re-sent for it.
  now = kT0 + 150 * kMs;
  EXPECT_EQ(lines(tick()), Lines{"HB 6"});
  now = kT0 + 250 * kMs + 1;
  a = tick();
  EXPECT_EQ(lines(a), Lines{"HB 7"});
  EXPECT_EQ(s.counter("acks_missing"), 2u);
  EXPECT_EQ(s.counter("command_resends"), 1u);
}

TEST_F(ControllerSessionTest, ARefusedStopIsAnErrorUntilAStopIsAcknowledged) {
  command = kResume;
  ready();
  ack(2);
  command = cmd(CommandOp::kStop, Source::kMonitor, "human at 0.9 m");
  EXPECT_EQ(lines(tick()), Lines{"STOP 3"});
  auto a = line("ACK 3 ERR brakes faulty");
  EXPECT_EQ(logs(a), Lines{"controller refused STOP 3: brakes faulty"});
  EXPECT_EQ(test::actions_of<Session::Log>(a)[0].level, Session::LogLevel::kError);
  EXPECT_EQ(s.counter("acks_err"), 1u);
  EXPECT_EQ(s.controller_error(), "controller refused STOP 3: brakes faulty");
  EXPECT_EQ(health().level, HealthLevel::kError);
  EXPECT_EQ(health().text, "controller refused STOP 3: brakes faulty");
  // A refused RESUME is counted and logged, not an error of the link.
  command = kResume;
  EXPECT_EQ(lines(tick()), Lines{"RESUME 4"});
  a = line("ACK 4 ERR not now");
  EXPECT_EQ(logs(a), Lines{"controller refused RESUME 4: not now"});
  EXPECT_EQ(s.counter("acks_err"), 2u);
  EXPECT_EQ(s.controller_error(), "controller refused STOP 3: brakes faulty");
  // Only an acknowledged STOP clears it.
  command = cmd(CommandOp::kStop, Source::kMonitor, "human at 0.9 m");
  EXPECT_EQ(lines(tick()), Lines{"STOP 5"});
  ack(5);
  EXPECT_EQ(s.controller_error(), "");
  EXPECT_EQ(health().level, HealthLevel::kOk);
  EXPECT_EQ(health().text, "STOP (human at 0.9 m)");
}

TEST_F(ControllerSessionTest, ASilentControllerIsDisconnected) {
  ready();  // the ACK of STOP 1 at kT0
  now = kT0 + 100 * kMs;
  ack(42);  // unknown, but a valid line: the controller is alive
  now = kT0 + 400 * kMs;
  line("GARBAGE");  // not a valid line: proves nothing
  now = kT0 + 600 * kMs;
  EXPECT_TRUE(test::actions_of<Session::Disconnect>(tick()).empty());  // exactly 500 ms
  ack(1);  // (stale, unknown) keeps it alive again
  now = kT0 + 1100 * kMs + 1;
  const auto a = tick();
  ASSERT_EQ(test::actions_of<Session::Disconnect>(a).size(), 1u);
  EXPECT_EQ(test::actions_of<Session::Disconnect>(a)[0].reason, "controller silent for 500 ms");
  EXPECT_TRUE(lines(a).empty());
  EXPECT_EQ(s.link(), Session::Link::kWaiting);
  EXPECT_EQ(s.counter("disconnects"), 1u);
  EXPECT_EQ(health().text, "controller waiting: controller silent for 500 ms");
}

TEST_F(ControllerSessionTest, ReconnectBackoffDoublesUpToTheMaximumAndRestartsAfterHello) {
  // Attempts at 0, then after 100, 200, 400, 800, 1600, 2000, 2000 ms.
  const DurationUs delays_ms[] = {100, 200, 400, 800, 1600, 2000, 2000};
  TimeUs attempt = kT0;
  for (int i = 0; i <= 7; ++i) {
    SCOPED_TRACE(i);
    now = attempt - 1;
    if (i > 0) {
      EXPECT_TRUE(tick().empty());
    }
    now = attempt;
    ASSERT_EQ(test::actions_of<Session::Connect>(tick()).size(), 1u);
    if (i == 7) break;
    EXPECT_EQ(s.reconnect_delay_us(), delays_ms[i] * kMs);
    const auto a = s.on_disconnected("10.0.0.2:30002: connect: Connection refused", now);
    EXPECT_EQ(test::actions_of<Session::Disconnect>(a).size(), 1u);
    ASSERT_EQ(test::actions_of<Session::Log>(a).size(), 1u);
    EXPECT_EQ(test::actions_of<Session::Log>(a)[0].key, "connect");
    EXPECT_EQ(test::actions_of<Session::Log>(a)[0].text, "cannot connect to the controller: 10.0.0.2:30002: connect: Connection "
                                            "refused; retrying in " + std::to_string(delays_ms[i]) + " ms");
    EXPECT_EQ(s.next_deadline_us(), attempt + delays_ms[i] * kMs);
    attempt += delays_ms[i] * kMs;
  }
  EXPECT_EQ(s.counter("connect_failures"), 7u);
  // The 8th attempt hangs: given up after the controller timeout (500 ms).
  EXPECT_EQ(s.next_deadline_us(), attempt + 500 * kMs + 1);
  now = attempt + 500 * kMs;
  EXPECT_TRUE(tick().empty());
  now += 1;
  auto a = tick();
  ASSERT_EQ(test::actions_of<Session::Disconnect>(a).size(), 1u);
  EXPECT_EQ(test::actions_of<Session::Disconnect>(a)[0].reason, "10.0.0.2:30002: connect timed out after 500 ms");
  EXPECT_EQ(s.counter("connect_failures"), 8u);
  // Connected and HELLO: the backoff starts again at 100 ms.
  now += 2000 * kMs;
  ready();
  EXPECT_EQ(s.reconnect_delay_us(), 100 * kMs);
  EXPECT_EQ(s.counter("disconnects"), 0u);
}

TEST_F(ControllerSessionTest, NothingButHelloIsAcceptedBeforeItAndNoMotionSent) {
  // Not connected: no line is acted on.
  EXPECT_TRUE(line("HELLO 1 rail7 7").empty());
  EXPECT_EQ(s.link(), Session::Link::kWaiting);
  command = kResume;
  connect();  // STOP 1, acknowledged: answers to its own lines are taken
  EXPECT_EQ(s.counter("acks_ok"), 1u);
  auto a = line(rl::format(state(1, 500.0)));
  EXPECT_TRUE(test::actions_of<Session::PublishState>(a).empty());
  EXPECT_EQ(logs(a), Lines{"STATE before HELLO dropped"});
  EXPECT_EQ(s.counter("protocol_errors"), 1u);
  // Heartbeats go out meanwhile; the RESUME in force does not.
  now += 50 * kMs;
  EXPECT_EQ(lines(tick()), Lines{"HB 2"});
  a = line("HELLO 1 rail7_b 7");  // another name, the same joint count: carries on
  EXPECT_EQ(logs(a), (Lines{"controller robot is 'rail7_b', the model 'rail7' (same joint count: carrying on)",
                            "controller HELLO: robot 'rail7_b', 7 joints"}));
  EXPECT_EQ(lines(tick()), Lines{"RESUME 3"});
  a = line("HELLO 1 rail7 7");
  EXPECT_EQ(logs(a), Lines{"second HELLO on one connection ignored"});
  EXPECT_EQ(s.counter("protocol_errors"), 2u);
  EXPECT_EQ(s.link(), Session::Link::kReady);
}

TEST_F(ControllerSessionTest, WakesForItsNextTimer) {
  EXPECT_EQ(s.next_deadline_us(), 0);  // connect at once
  connect();                            // at kT0; ACK 1 at kT0
  EXPECT_EQ(s.next_deadline_us(), kT0 + 50 * kMs);  // heartbeat
  now = kT0 + 20 * kMs;
  command = kResume;
  line("HELLO 1 rail7 7");
  EXPECT_EQ(lines(tick()), Lines{"RESUME 2"});
  EXPECT_EQ(s.next_deadline_us(), kT0 + 50 * kMs);
  now = kT0 + 50 * kMs;
  EXPECT_EQ(lines(tick()), Lines{"HB 3"});
  // Heartbeat at 100 ms, RESUME 2's ACK overdue at 120 ms + 1 µs: the heartbeat first.
  EXPECT_EQ(s.next_deadline_us(), kT0 + 100 * kMs);
}

TEST(ControllerHealth, ErrorWhileNotReadyWarnWhileStoppedByStartupWatchdogOrSkew) {
  Session s{config()};
  EXPECT_EQ(controller_health(s, kResume, std::nullopt).level, HealthLevel::kError);
  EXPECT_EQ(controller_health(s, kResume, std::nullopt).text, "controller waiting: not connected yet");
  s.tick(kT0, kStartupStop);
  s.on_connected(kT0);
  s.on_line("HELLO 1 rail7 7", kT0);
  EXPECT_EQ(controller_health(s, kStartupStop, std::nullopt).level, HealthLevel::kWarn);
  EXPECT_EQ(controller_health(s, kWatchdogStop, std::nullopt).level, HealthLevel::kWarn);
  EXPECT_EQ(controller_health(s, kWatchdogStop, std::nullopt).text, "STOP (watchdog: no valid command for 101 ms)");
  const RobotCommand operator_stop = cmd(CommandOp::kStop, Source::kRestriction, "operator");
  EXPECT_EQ(controller_health(s, operator_stop, std::nullopt).level, HealthLevel::kOk);
  const RobotCommand slow = cmd(CommandOp::kSlow, Source::kMonitor, "human at 2 m", 0.25);
  EXPECT_EQ(controller_health(s, slow, std::nullopt).level, HealthLevel::kOk);
  EXPECT_EQ(controller_health(s, slow, std::nullopt).text, "SLOW 0.250000 m/s (human at 2 m)");
  const HealthVerdict skewed = controller_health(s, kResume, std::string("clock skew: 0.3 s ahead"));
  EXPECT_EQ(skewed.level, HealthLevel::kWarn);
  EXPECT_EQ(skewed.text, "clock skew: 0.3 s ahead; RESUME (monitor)");
  // A controller fault outranks the skew.
  s.on_line("ACK 1 ERR no", kT0);
  EXPECT_EQ(controller_health(s, kResume, std::string("clock skew: 0.3 s ahead")).level, HealthLevel::kError);
}

}  // namespace
}  // namespace ssm::core
