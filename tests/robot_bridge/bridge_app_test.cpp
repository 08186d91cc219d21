// Process tests of robot_bridge: the real BridgeApp on memq:// LCM, a real TCP
// connection to a FakeController played by the test, time from a ManualClock.
// Two paths end to end; the link's decisions are unit-tested on
// core::ControllerSession (tests/core/devices/controller_session_test.cpp).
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

// The whole path over real TCP and LCM: connect, STOP first, HELLO; an
// unsigned RESUME ignored and counted, the monitor's signed one forwarded;
// STATE lines become signed ROBOT_STATE and ROBOT_CIRCLES (forward
// kinematics); the wall clock stepping 0.5 s ahead moves the stamps at once
// (below the controller-clock estimator's 1 s jump threshold: only mapping
// onto the monotonic clock, then adding wall minus monotonic, does that) but
// not the watchdog, which sends STOP after 100 ms of the monitor's silence on
// the monotonic clock; all of it in the published HEALTH. (Every decision of the
// link is unit-tested in tests/core/devices/controller_session_test.cpp.)
TEST_F(BridgeTest, ConnectsForwardsTheMonitorsCommandsAndPublishesStates) {
  connect_ready();
  ASSERT_FALSE(ctl.lines().empty());
  EXPECT_EQ(ctl.lines().front(), "STOP 1");
  EXPECT_EQ(app->command().source, core::RobotCommand::Source::kStartup);

  command(core::CommandOp::kResume, /*sign=*/false);
  pump(10);
  EXPECT_EQ(ctl.commands(), std::vector<std::string>{"STOP"});
  EXPECT_EQ(app->health().counter("rejected_unsigned"), 1.0);
  EXPECT_EQ(app->health().counter("commands_ignored"), 1.0);
  command(core::CommandOp::kResume);
  ASSERT_TRUE(pump_until([&] { return last_command() == "RESUME"; }));
  EXPECT_EQ(app->command().source, core::RobotCommand::Source::kMonitor);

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
  EXPECT_GT(st.last_ack_seq, 0);
  EXPECT_NEAR(static_cast<double>(st.utime - clock.now_utime()), 0.0, 20'000.0);
  const ssm::robot_circles_t& rc = circles.back();
  ASSERT_EQ(rc.ncircles, 4);
  EXPECT_EQ(rc.utime, st.utime);
  const auto expected = core::point_positions(model, *core::rail_joints_for_tcp_x(model, -0.496));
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
  EXPECT_NEAR(rc.circles[0].x_m, -0.496, 1e-6);  // the tool circle is the TCP

  // The monitor's last command, then the wall clock steps 0.5 s ahead.
  command(core::CommandOp::kResume);
  clock.step_utime(500'000);
  for (int i = 0; i < 10; ++i) {
    controller_time_s += 0.01;
    send_state(-0.496);
    advance_ms(10);
    ASSERT_EQ(last_command(), "RESUME") << "after " << (i + 1) * 10 << " ms";
  }
  EXPECT_NEAR(static_cast<double>(states.back().utime - clock.now_utime()), 0.0, 20'000.0);
  advance_ms(1);  // 101 ms of monotonic time since the last command
  ASSERT_TRUE(pump_until([&] { return last_command() == "STOP"; }));
  EXPECT_EQ(app->command().source, core::RobotCommand::Source::kWatchdog);
  EXPECT_EQ(app->link(), BridgeApp::Link::kReady);

  clock.advance_us(200'000);
  ASSERT_TRUE(pump_until([&] { return !health.empty() && find_metric(health.back(), "watchdog_trips") == 1.0; }));
  const ssm::health_t& h = health.back();
  EXPECT_EQ(h.instance, "rail7");
  EXPECT_EQ(h.level, ssm::health_t::LEVEL_WARN);
  EXPECT_EQ(metric(h, "connects"), 1.0);
  EXPECT_EQ(metric(h, "connected"), 1.0);
  EXPECT_EQ(metric(h, "states"), 12.0);
  EXPECT_EQ(metric(h, "commands_accepted"), 2.0);
  EXPECT_EQ(metric(h, "rejected_unsigned"), 1.0);
  EXPECT_FALSE(find_metric(h, "disconnects"));
}

// A failure path over real TCP: a controller with another joint count is
// closed on (the socket really shuts), the robot stays stopped, HEALTH says
// ERROR; after the backoff the bridge connects again and starts with STOP.
TEST_F(BridgeTest, WrongJointCountClosesAndReconnectsStopped) {
  ASSERT_TRUE(pump_until([&] { return ctl.connected() && app->link() == BridgeApp::Link::kAwaitingHello; }));
  command(core::CommandOp::kResume);
  ctl.send("HELLO 1 other 6\n");
  ASSERT_TRUE(pump_until([&] { return app->link() == BridgeApp::Link::kWaiting; }));
  ASSERT_TRUE(pump_until([&] { return !ctl.connected(); })) << "the bridge did not close the socket";
  EXPECT_EQ(ctl.commands(), std::vector<std::string>{"STOP"});
  EXPECT_EQ(app->health().counter("protocol_errors"), 1.0);
  EXPECT_EQ(app->health().counter("disconnects"), 1.0);
  const ssm::health_t h = app->health().snapshot(clock.now_utime(), clock.now_mono());
  EXPECT_EQ(h.level, ssm::health_t::LEVEL_ERROR);
  EXPECT_EQ(h.status_text, "controller waiting: controller robot 'other' has 6 joints, the model 'rail7' 7");
  clock.advance_us(99'000);
  pump(10);
  EXPECT_FALSE(ctl.connected()) << "reconnected before the backoff";

  ctl.clear_lines();
  clock.advance_us(1'000);  // the backoff's 100 ms
  ASSERT_TRUE(pump_until([&] { return ctl.connected() && !ctl.lines().empty(); }));
  EXPECT_EQ(ctl.lines().front(), "STOP 1");
  ctl.send("HELLO 1 rail7 7\n");
  ASSERT_TRUE(pump_until([&] { return app->link() == BridgeApp::Link::kReady; }));
  pump(10);
  EXPECT_EQ(last_command(), "STOP") << "a new connection waits for the monitor's next command";
  command(core::CommandOp::kResume);
  ASSERT_TRUE(pump_until([&] { return last_command() == "RESUME"; }));
}

}  // namespace
}  // namespace ssm::robot_bridge
