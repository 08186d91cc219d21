// Process tests of robot_bridge: the real BridgeApp on memq:// LCM, a real TCP
// connection to a FakeController played by the test, time from a ManualClock.
#include "robot_bridge/bridge_app.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <memory>

#include "fake_controller.hpp"
#include "common/auth_test_util.hpp"
#include "common/health_test_util.hpp"
#include "robot_bridge/lcm_convert.hpp"
#include "ssm/common/command_codec.hpp"
#include "ssm/common/signed_channel.hpp"
#include "ssm/core/cell/robot_model.hpp"
#include "ssm/health_t.hpp"

namespace ssm::robot_bridge {
namespace {

namespace rl = core::robot_line;
using test::FakeController;

constexpr const char* kMonitor = "ssm_monitor";

using ssm::test::test_key;

using ssm::test::find_metric;
using ssm::test::metric;

class BridgeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(lcm.good());
    lcm.subscribe("ROBOT_STATE", &BridgeTest::on_state, this);
    lcm.subscribe("ROBOT_CIRCLES", &BridgeTest::on_circles, this);
    lcm.subscribe("HEALTH", &BridgeTest::on_health, this);
    model = core::load_robot_model(SSM_SOURCE_DIR "/config/robots/rail7.yaml");
    app = std::make_unique<BridgeApp>(lcm, clock, make_config());
  }

  BridgeConfig make_config() {
    BridgeConfig cfg;
    cfg.controller_host = "127.0.0.1";
    cfg.controller_port = ctl.port();
    cfg.model = model;
    cfg.signing.sender = "robot_bridge";
    cfg.signing.key = test_key();
    cfg.command_input.sender = kMonitor;
    cfg.command_input.keys = {test_key()};
    cfg.command_input.max_age_us = 500'000;
    cfg.command_input.max_future_us = 200'000;
    cfg.command_input.max_clock_skew_us = 200'000;
    cfg.velocity.tau_s = 0.0;  // raw differences: velocities are exact in the test
    cfg.health_rate_hz = 10.0;
    cfg.instance = "rail7";
    return cfg;
  }

  // Every ROBOT_STATE and ROBOT_CIRCLES must carry a valid tag as robot_bridge.
  bool signed_by_bridge(const lcm::ReceiveBuffer* rbuf, const std::string& sender) const {
    const std::vector<core::AuthKey> keys{test_key()};
    return sender == "robot_bridge" &&
           common::check_bytes(rbuf->data, rbuf->data_size, keys) == core::TagCheck::kValid;
  }
  void on_state(const lcm::ReceiveBuffer* rbuf, const std::string&, const ssm::robot_state_t* m) {
    EXPECT_TRUE(signed_by_bridge(rbuf, m->sender));
    EXPECT_GT(m->sender_seq, last_out_seq);
    last_out_seq = m->sender_seq;
    states.push_back(*m);
  }
  void on_circles(const lcm::ReceiveBuffer* rbuf, const std::string&, const ssm::robot_circles_t* m) {
    EXPECT_TRUE(signed_by_bridge(rbuf, m->sender));
    EXPECT_GT(m->sender_seq, last_out_seq);
    last_out_seq = m->sender_seq;
    circles.push_back(*m);
  }
  void on_health(const lcm::ReceiveBuffer*, const std::string&, const ssm::health_t* m) {
    if (m->process == "robot_bridge") health.push_back(*m);
  }

  // Runs the bridge and the controller side a few rounds (real I/O, no clock change).
  void pump(int rounds = 4) {
    for (int i = 0; i < rounds; ++i) {
      app->spin_once(2);
      ctl.try_accept();
      ctl.poll_lines();
    }
  }
  bool pump_until(const std::function<bool()>& done, int rounds = 500) {
    for (int i = 0; i < rounds; ++i) {
      if (done()) return true;
      pump(1);
    }
    return done();
  }
  void advance_ms(int ms) {
    clock.advance_us(static_cast<core::DurationUs>(ms) * 1000);
    pump();
  }

  void connect_ready() {
    ASSERT_TRUE(pump_until([&] { return ctl.connected() && app->link() == BridgeApp::Link::kAwaitingHello; }));
    ctl.send("HELLO 1 rail7 7\n");
    ASSERT_TRUE(pump_until([&] { return app->link() == BridgeApp::Link::kReady; }));
  }

  rl::State state_at(double tcp_x, double speed = 0.5, double override = 1.0, rl::Motion m = rl::Motion::kRunning) {
    rl::State s;
    s.seq = ++state_seq;
    s.time_s = controller_time_s;
    const auto q = core::rail_joints_for_tcp_x(model, tcp_x);
    EXPECT_TRUE(q.has_value());
    s.joints.assign(q->data(), q->data() + q->size());
    const Eigen::Vector3d p = core::tcp_position(model, *q);
    s.tcp_xyz_m = {p.x(), p.y(), p.z()};
    s.tcp_rpy_rad = {M_PI, 0.0, 0.0};
    s.shoulder = 1;
    s.elbow = 1;
    s.speed_m_s = speed;
    s.override = override;
    s.motion = m;
    return s;
  }
  void send_state(double tcp_x, double speed = 0.5, double override = 1.0, rl::Motion m = rl::Motion::kRunning) {
    ctl.send(rl::format(state_at(tcp_x, speed, override, m)));
  }

  // Publishes an SSM_COMMAND as the monitor does (MessageSigner over the LCM
  // encoding, sender_seq `seq`), or unsigned (all-zero tag) when !sign.
  void command(core::CommandOp op, bool sign = true, std::string sender = kMonitor, double limit = 0.0,
               core::DurationUs age_us = 0, std::optional<std::int64_t> seq = std::nullopt,
               core::AuthKey key = test_key()) {
    core::CommandFields c;
    c.utime = clock.now_utime() - age_us;
    c.seq = seq ? *seq : ++monitor_seq;
    c.sender = std::move(sender);
    c.op = op;
    c.speed_limit_m_s = limit;
    c.reason = "test";
    ssm::ssm_command_t msg = common::encode_command(c);
    if (sign) {
      common::MessageSigner signer(c.sender, key, c.seq - 1);
      signer.publish(lcm, "SSM_COMMAND", msg, clock.now_utime());
    } else {
      lcm.publish("SSM_COMMAND", &msg);
    }
    pump();
  }

  // The last command line the controller received ("STOP", "RESUME", "SLOW 0.25").
  std::string last_command() const {
    const auto c = ctl.commands();
    return c.empty() ? "" : c.back();
  }

  lcm::LCM lcm{"memq://"};
  common::ManualClock clock{1'700'000'000'000'000};
  FakeController ctl;
  core::RobotModel model;
  std::unique_ptr<BridgeApp> app;
  std::vector<ssm::robot_state_t> states;
  std::vector<ssm::robot_circles_t> circles;
  std::vector<ssm::health_t> health;
  std::int64_t monitor_seq = 100;
  std::int64_t last_out_seq = 0;
  std::int64_t state_seq = 0;
  double controller_time_s = 500.0;
};

TEST_F(BridgeTest, ConnectsStoppedAndStaysStoppedUntilTheMonitorSpeaks) {
  connect_ready();
  // The first line on a new connection is a STOP (the robot stays stopped).
  ASSERT_FALSE(ctl.lines().empty());
  EXPECT_EQ(ctl.lines().front(), "STOP 1");
  EXPECT_EQ(app->command().op, core::CommandOp::kStop);
  EXPECT_EQ(app->command().source, core::RobotCommand::Source::kStartup);
}

TEST_F(BridgeTest, StateBecomesRobotStateAndCirclesFromForwardKinematics) {
  connect_ready();
  send_state(-0.5);
  ASSERT_TRUE(pump_until([&] { return circles.size() == 1; }));
  controller_time_s += 0.008;
  send_state(-0.496);  // 0.004 m in 8 ms: 0.5 m/s along +x
  ASSERT_TRUE(pump_until([&] { return circles.size() == 2; }));
  ASSERT_EQ(states.size(), 2u);

  const ssm::robot_state_t& st = states.back();
  EXPECT_EQ(st.seq, 2);
  EXPECT_EQ(st.njoints, 7);
  EXPECT_EQ(st.controller_utime, 500'008'000);
  EXPECT_DOUBLE_EQ(st.commanded_speed_m_s, 0.5);
  EXPECT_DOUBLE_EQ(st.speed_override, 1.0);
  EXPECT_EQ(st.motion_state, ssm::robot_state_t::MOTION_RUNNING);
  EXPECT_EQ(st.config_shoulder, 1);

  const ssm::robot_circles_t& rc = circles.back();
  ASSERT_EQ(rc.ncircles, 4);
  EXPECT_EQ(rc.utime, st.utime);
  const auto q = core::rail_joints_for_tcp_x(model, -0.496);
  const auto expected = core::point_positions(model, *q);
  ASSERT_EQ(expected.size(), 4u);
  const char* names[] = {"tool", "forearm", "elbow", "base"};
  for (int i = 0; i < 4; ++i) {
    SCOPED_TRACE(names[i]);
    EXPECT_EQ(rc.circles[i].name, names[i]);
    EXPECT_NEAR(rc.circles[i].x_m, expected[i].position_m.x(), 1e-9);
    EXPECT_NEAR(rc.circles[i].y_m, expected[i].position_m.y(), 1e-9);
    EXPECT_DOUBLE_EQ(rc.circles[i].radius_m, expected[i].radius_m);
    // The whole arm rides the rail: every point moves at the TCP's 0.5 m/s.
    EXPECT_NEAR(rc.circles[i].vx_m_s, 0.5, 1e-6);
    EXPECT_NEAR(rc.circles[i].vy_m_s, 0.0, 1e-6);
  }
  // The tool circle is the TCP itself (the model's tcp is the tool point).
  EXPECT_NEAR(rc.circles[0].x_m, -0.496, 1e-6);
  EXPECT_NEAR(rc.circles[0].y_m, 0.0, 1e-6);
}

TEST_F(BridgeTest, SignedResumeIsForwarded) {
  connect_ready();
  command(core::CommandOp::kResume);
  ASSERT_TRUE(pump_until([&] { return last_command() == "RESUME"; }));
  EXPECT_EQ(app->command().source, core::RobotCommand::Source::kMonitor);
  EXPECT_EQ(app->health().counter("commands_accepted"), 1.0);
}

TEST_F(BridgeTest, UnsignedStaleReplayedAndForgedResumesAreRejectedAndReported) {
  connect_ready();
  command(core::CommandOp::kResume, /*sign=*/false);
  command(core::CommandOp::kResume, true, kMonitor, 0.0, /*age_us=*/2'000'000);
  core::AuthKey wrong = test_key();
  wrong[0] ^= 0xff;
  command(core::CommandOp::kResume, true, kMonitor, 0.0, 0, std::nullopt, wrong);
  command(core::CommandOp::kResume, true, "intruder");
  pump(10);
  EXPECT_EQ(last_command(), "STOP");
  EXPECT_EQ(ctl.commands().size(), 1u);  // only the connection's initial STOP

  // A valid one, then the very same message again (a replay).
  command(core::CommandOp::kResume, true, kMonitor, 0.0, 0, /*seq=*/500);
  ASSERT_TRUE(pump_until([&] { return last_command() == "RESUME"; }));
  command(core::CommandOp::kStop, true, kMonitor, 0.0, 0, 501);
  ASSERT_TRUE(pump_until([&] { return last_command() == "STOP"; }));
  command(core::CommandOp::kResume, true, kMonitor, 0.0, 0, /*seq=*/500);  // replayed seq
  pump(10);
  EXPECT_EQ(last_command(), "STOP");

  auto& h = app->health();
  EXPECT_EQ(h.counter("rejected_unsigned"), 1.0);
  EXPECT_EQ(h.counter("rejected_out_of_window"), 1.0);
  EXPECT_EQ(h.counter("rejected_bad_tag"), 1.0);
  EXPECT_EQ(h.counter("rejected_unknown_sender"), 1.0);
  EXPECT_EQ(h.counter("rejected_replayed"), 1.0);
  EXPECT_EQ(h.counter("commands_ignored"), 5.0);
  EXPECT_EQ(h.counter("commands_accepted"), 2.0);

  // And they are in the published HEALTH.
  clock.advance_us(200'000);
  command(core::CommandOp::kStop, true, kMonitor, 0.0, 0, 502);
  ASSERT_TRUE(pump_until([&] { return !health.empty() && find_metric(health.back(), "rejected_replayed") == 1.0; }));
  EXPECT_EQ(metric(health.back(), "rejected_unsigned"), 1.0);
  EXPECT_EQ(health.back().instance, "rail7");
}

TEST_F(BridgeTest, StopFromAnyoneIsObeyed) {
  connect_ready();
  command(core::CommandOp::kResume);
  ASSERT_TRUE(pump_until([&] { return last_command() == "RESUME"; }));
  command(core::CommandOp::kStop, /*sign=*/false, "operator");
  ASSERT_TRUE(pump_until([&] { return last_command() == "STOP"; }));
  EXPECT_EQ(app->command().source, core::RobotCommand::Source::kRestriction);
  EXPECT_EQ(app->health().counter("commands_restriction"), 1.0);
  EXPECT_EQ(app->health().counter("rejected_unsigned"), 1.0);  // counted, yet obeyed
  EXPECT_EQ(app->health().counter("commands_ignored"), 0.0);
  // The monitor's RESUME cannot lift it early.
  advance_ms(40);
  command(core::CommandOp::kResume);
  pump(10);
  EXPECT_EQ(last_command(), "STOP");
}

TEST_F(BridgeTest, MonitorSilenceLongerThanTheTimeoutSendsStop) {
  connect_ready();
  command(core::CommandOp::kResume);
  ASSERT_TRUE(pump_until([&] { return last_command() == "RESUME"; }));
  // 100 ms of silence is still within the timeout (heartbeats keep flowing).
  for (int i = 0; i < 10; ++i) {
    send_state(0.0);
    advance_ms(10);
  }
  EXPECT_EQ(last_command(), "RESUME");
  EXPECT_EQ(app->health().counter("watchdog_trips"), 0.0);
  EXPECT_GE(ctl.lines().size(), 3u);  // HB lines went out
  advance_ms(1);  // 101 ms
  ASSERT_TRUE(pump_until([&] { return last_command() == "STOP"; }));
  EXPECT_EQ(app->command().source, core::RobotCommand::Source::kWatchdog);
  EXPECT_EQ(app->health().counter("watchdog_trips"), 1.0);
  // The next valid command lets it move again.
  command(core::CommandOp::kResume);
  ASSERT_TRUE(pump_until([&] { return last_command() == "RESUME"; }));
}

// The watchdog runs on the monotonic clock: the host's wall clock stepping 10 s
// back (which an epoch watchdog would read as 10 s of grace) or 10 s forward
// (read as an instant timeout, and as a silent controller) while the monitor
// falls silent changes nothing: STOP exactly after command_timeout (100 ms).
// The published stamps follow the stepped wall clock.
class BridgeWallStepTest : public BridgeTest, public ::testing::WithParamInterface<core::DurationUs> {};

TEST_P(BridgeWallStepTest, StopsAfterTheTimeoutOnTheMonotonicClock) {
  const core::DurationUs step_us = GetParam();
  connect_ready();
  for (int i = 0; i < 5; ++i) {  // the monitor's 20 Hz RESUMEs
    send_state(0.0);
    command(core::CommandOp::kResume);
    advance_ms(50);
    controller_time_s += 0.05;  // the controller's clock runs steadily
  }
  send_state(0.0);
  command(core::CommandOp::kResume);  // the last one; the monitor falls silent
  ASSERT_TRUE(pump_until([&] { return last_command() == "RESUME"; }));
  clock.step_utime(step_us);
  for (int i = 0; i < 10; ++i) {
    send_state(0.0);
    advance_ms(10);
    controller_time_s += 0.01;
    ASSERT_EQ(last_command(), "RESUME") << "after " << (i + 1) * 10 << " ms";
  }
  EXPECT_EQ(app->link(), BridgeApp::Link::kReady);
  advance_ms(1);  // 101 ms of monotonic time since the last command
  ASSERT_TRUE(pump_until([&] { return last_command() == "STOP"; }));
  EXPECT_EQ(app->command().source, core::RobotCommand::Source::kWatchdog);
  EXPECT_EQ(app->health().counter("watchdog_trips"), 1.0);
  EXPECT_EQ(app->link(), BridgeApp::Link::kReady);
  EXPECT_EQ(app->health().counter("disconnects"), 0.0);
  // ROBOT_STATE is stamped on the (stepped) wall clock.
  send_state(0.0);
  const std::size_t n = states.size();
  ASSERT_TRUE(pump_until([&] { return states.size() > n; }));
  EXPECT_NEAR(static_cast<double>(states.back().utime - clock.now_utime()), 0.0, 20'000.0);
  // The monitor speaks again (its stamps on the stepped clock too): it moves again.
  command(core::CommandOp::kResume);
  ASSERT_TRUE(pump_until([&] { return last_command() == "RESUME"; }));
}

// 0.5 s: below the controller-clock estimator's 1 s jump threshold, so only mapping onto the
// monotonic clock (then adding wall minus monotonic) makes the stamps follow the step.
INSTANTIATE_TEST_SUITE_P(BackAndForward, BridgeWallStepTest,
                         ::testing::Values(-10'000'000, -500'000, 500'000, 10'000'000));

TEST_F(BridgeTest, AfterItsOwnStallTheBridgeSendsTheCommandInForceAgain) {
  connect_ready();
  command(core::CommandOp::kResume);
  ASSERT_TRUE(pump_until([&] { return last_command() == "RESUME"; }));
  const std::size_t before = ctl.commands().size();
  // The loop stalled for 200 ms (the controller's watchdog may have tripped);
  // the monitor's command queued meanwhile arrives first.
  clock.advance_us(200'000);
  send_state(0.0);
  command(core::CommandOp::kResume);
  ASSERT_TRUE(pump_until([&] { return ctl.commands().size() == before + 1; }));
  EXPECT_EQ(last_command(), "RESUME");
  EXPECT_EQ(app->health().counter("stall_resends"), 1.0);
  // Regular heartbeats afterwards: no more re-sends.
  for (int i = 0; i < 10; ++i) {
    send_state(0.0);
    if (i % 2 == 0) command(core::CommandOp::kResume);
    advance_ms(20);
  }
  EXPECT_EQ(app->health().counter("stall_resends"), 1.0);
  EXPECT_EQ(ctl.commands().size(), before + 1);
}

TEST_F(BridgeTest, SlowIsForwardedAsACapAndTheOverrideChecked) {
  connect_ready();
  command(core::CommandOp::kSlow, true, kMonitor, 0.25);
  ASSERT_TRUE(pump_until([&] { return last_command() == "SLOW 0.25"; }));
  pump(5);  // the ACK
  // Program at 0.5 m/s: override min(1, 0.25 / 0.5) = 0.5 is right.
  send_state(0.0, 0.5, 0.5, rl::Motion::kSlow);
  // A program at 0.2 m/s is not slowed further: override 1 is right too.
  send_state(0.0, 0.2, 1.0, rl::Motion::kRunning);
  pump(10);
  EXPECT_EQ(app->health().counter("override_violations"), 0.0);
  // A controller that scales instead (or ignores the cap) is reported.
  send_state(0.0, 0.5, 0.8, rl::Motion::kSlow);
  ASSERT_TRUE(pump_until([&] { return app->health().counter("override_violations") == 1.0; }));
  // A higher limit must be signed; an unsigned lower one restricts.
  command(core::CommandOp::kSlow, false, "operator", 0.5);
  pump(10);
  EXPECT_EQ(last_command(), "SLOW 0.25");
  EXPECT_EQ(app->health().counter("rejected_unsigned"), 1.0);
  command(core::CommandOp::kSlow, false, "operator", 0.1);
  ASSERT_TRUE(pump_until([&] { return last_command() == "SLOW 0.1"; }));
}

TEST_F(BridgeTest, MalformedControllerLinesAreCountedAndDropped) {
  connect_ready();
  const std::vector<std::string> bad = {
      "GARBAGE 1 2 3\n",
      "STATE 1 nan\n",
      "STATE x 1 2 3\n",
      "STATE 1 500.0 0 0 1.37 3.14 0 0 7 0 0 0 0 0 0\n",  // too few tokens
      std::string("\x01\x02\xff\xfe binary\n"),
      std::string(3000, 'A') + "\n",                        // over-long
      "ACK\n",
      "HELLO one two three\n",
      "STATE 1 500.0 0 0 1.37 3.14 0 0 999999999999 0\n",   // huge count
  };
  for (const auto& b : bad) ctl.send(b);
  // A line split across two writes is still one line.
  const std::string good = rl::format(state_at(0.25));
  ctl.send(good.substr(0, 20));
  pump(3);
  ctl.send(good.substr(20));
  ASSERT_TRUE(pump_until([&] { return circles.size() == 1; }));
  EXPECT_EQ(app->link(), BridgeApp::Link::kReady);
  EXPECT_GE(app->health().counter("parse_errors"), static_cast<double>(bad.size()));
  EXPECT_NEAR(circles.back().circles[0].x_m, 0.25, 1e-6);
}

TEST_F(BridgeTest, WrongJointCountClosesAndKeepsTheRobotStopped) {
  ASSERT_TRUE(pump_until([&] { return ctl.connected() && app->link() == BridgeApp::Link::kAwaitingHello; }));
  ctl.send("HELLO 1 other 6\n");
  ASSERT_TRUE(pump_until([&] { return app->link() == BridgeApp::Link::kWaiting; }));
  EXPECT_EQ(app->health().counter("protocol_errors"), 1.0);
  EXPECT_EQ(app->command().op, core::CommandOp::kStop);
}

}  // namespace
}  // namespace ssm::robot_bridge
