#include "ssm/core/devices/ur_session.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace ssm::core {
namespace {

using S = UrSession;
namespace db = ur_dashboard;

RobotModel ur5e() { return load_robot_model(std::string(SSM_SOURCE_DIR) + "/config/robots/ur5e.yaml"); }

RobotCommand cmd(CommandOp op, double limit = 0.0) {
  RobotCommand c;
  c.op = op;
  c.limit_m_s = limit;
  c.source = RobotCommand::Source::kMonitor;
  return c;
}

// A session with a scripted controller on both connections. The controller's
// side decodes what the session sends with the codec's controller half.
struct Rig {
  UrSessionConfig cfg;
  S s;
  TimeUs now = 1'000'000;
  RobotCommand command = cmd(CommandOp::kStop);
  std::vector<rtde::ToController> rtde_sent;  // since the last take
  std::vector<std::string> dash_sent;
  int connects_rtde = 0, connects_dash = 0, closes = 0, fresh = 0, published = 0;
  std::optional<S::PublishState> last_state;

  static UrSessionConfig make_cfg() {
    UrSessionConfig c;
    c.model = ur5e();
    c.programmed_speed_m_s = 0.5;
    c.data_timeout_us = 1'000'000;  // the tests step time in large strides
    return c;
  }
  Rig() : cfg(make_cfg()), s(cfg) {}
  explicit Rig(UrSessionConfig c) : cfg(std::move(c)), s(cfg) {}

  void run(S::Actions a) {
    for (auto& x : a) {
      if (auto* c = std::get_if<S::Connect>(&x)) (c->conn == S::Conn::kRtde ? connects_rtde : connects_dash)++;
      if (auto* snd = std::get_if<S::Send>(&x)) {
        if (snd->conn == S::Conn::kRtde) {
          rtde::Framer f;
          f.feed(snd->bytes);
          while (auto e = f.next())
            rtde_sent.push_back(std::get<rtde::ToController>(rtde::decode_to_controller(std::get<rtde::Frame>(*e))));
        } else {
          dash_sent.push_back(snd->bytes);
        }
      }
      if (std::holds_alternative<S::Close>(x)) ++closes;
      if (std::holds_alternative<S::RequireFreshCommand>(x)) ++fresh;
      if (auto* p = std::get_if<S::PublishState>(&x)) {
        ++published;
        last_state = *p;
      }
    }
  }
  void tick() { run(s.tick(now, command)); }
  void rtde_in(const rtde::FromController& p) {
    run(s.on_bytes(S::Conn::kRtde, rtde::encode_reply(p), now));
    tick();
  }
  void dash_in(std::string line) {
    run(s.on_bytes(S::Conn::kDashboard, line + "\n", now));
    tick();
  }
  // Both connections up, handshake done, the welcome and remote query answered.
  void bring_up() {
    tick();
    run(s.on_connected(S::Conn::kRtde, now));
    run(s.on_connected(S::Conn::kDashboard, now));
    rtde_in(rtde::ProtocolVersionReply{true});
    rtde_in(rtde::UrcontrolVersion{5, 11, 0, 0});
    rtde_in(rtde::SetupOutputsReply{1, {"DOUBLE", "VECTOR6D", "VECTOR6D", "VECTOR6D", "VECTOR6D", "DOUBLE", "DOUBLE",
                                        "UINT32", "INT32", "UINT32"}});
    rtde_in(rtde::SetupInputsReply{2, {"UINT32", "DOUBLE"}});
    rtde_in(rtde::StartReply{true});
    dash_in(std::string(db::kWelcome));
    dash_in("true");
  }
  // A consistent sample at joints q (the model's FK, reported in the DH base frame).
  ur::ArmState arm(Eigen::Matrix<double, 6, 1> q, std::uint32_t runtime = 2, double scaling = 1.0) const {
    ur::ArmState a;
    a.timestamp_s = static_cast<double>(now) * 1e-6;
    for (int i = 0; i < 6; ++i) a.actual_q[i] = q[i];
    const Eigen::Vector3d p = cfg.model.base.inverse() * tcp_position(cfg.model, q);
    a.actual_tcp_pose = {p.x(), p.y(), p.z(), 0, 0, 0};
    a.target_speed_fraction = scaling;
    a.speed_scaling = scaling;
    a.runtime_state = runtime;
    a.robot_mode = 7;
    a.safety_status_bits = ur::safety_bit::kNormalMode;
    return a;
  }
  void data(const ur::ArmState& a) {
    const rtde::Recipe r{1, ur::output_names(), ur::output_types()};
    rtde_in(std::get<rtde::DataPackage>(rtde::encode_data(r, ur::to_values(a))));
  }
  // The slider values sent since the last call.
  std::vector<double> sliders() {
    std::vector<double> out;
    for (const auto& p : rtde_sent)
      if (const auto* d = std::get_if<rtde::DataPackage>(&p)) {
        const rtde::Recipe in{2, ur::input_names(), ur::input_types()};
        const auto v = std::get<std::vector<rtde::Value>>(rtde::decode_data(in, *d));
        EXPECT_EQ(std::get<std::uint32_t>(v[0]), 1u);  // mask: set the slider
        out.push_back(std::get<double>(v[1]));
      }
    rtde_sent.clear();
    return out;
  }
  std::vector<std::string> dash() { return std::exchange(dash_sent, {}); }
};

const Eigen::Matrix<double, 6, 1> kHome = (Eigen::Matrix<double, 6, 1>() << -M_PI / 2, -M_PI / 2, M_PI / 2,
                                           -M_PI / 2, -M_PI / 2, 0).finished();

TEST(UrSession, SliderFractionIsLimitOverProgrammedSpeedClamped) {
  // 0.2 / 0.5 = 0.4; 0.001 / 0.5 = 0.002 -> 0.01; 2 / 0.5 = 4 -> 1; NaN -> STOP's 0.01.
  EXPECT_DOUBLE_EQ(slider_fraction_for(cmd(CommandOp::kSlow, 0.2), 0.5, 0.01), 0.4);
  EXPECT_DOUBLE_EQ(slider_fraction_for(cmd(CommandOp::kSlow, 0.001), 0.5, 0.01), 0.01);
  EXPECT_DOUBLE_EQ(slider_fraction_for(cmd(CommandOp::kSlow, 2.0), 0.5, 0.01), 1.0);
  EXPECT_DOUBLE_EQ(slider_fraction_for(cmd(CommandOp::kSlow, std::nan("")), 0.5, 0.01), 0.01);
  EXPECT_DOUBLE_EQ(slider_fraction_for(cmd(CommandOp::kStop), 0.5, 0.01), 0.01);
  EXPECT_DOUBLE_EQ(slider_fraction_for(cmd(CommandOp::kResume), 0.5, 0.01), 1.0);
}

TEST(UrSession, HandshakeAsksVersionRecipesThenStarts) {
  Rig r;
  r.tick();
  EXPECT_EQ(r.connects_rtde, 1);
  EXPECT_EQ(r.connects_dash, 1);
  r.run(r.s.on_connected(S::Conn::kRtde, r.now));
  ASSERT_EQ(r.rtde_sent.size(), 1u);
  EXPECT_EQ(std::get<rtde::RequestProtocolVersion>(r.rtde_sent[0]).version, 2);
  r.rtde_in(rtde::ProtocolVersionReply{true});
  EXPECT_TRUE(std::holds_alternative<rtde::GetUrcontrolVersion>(r.rtde_sent.at(1)));
  r.rtde_in(rtde::UrcontrolVersion{5, 11, 0, 0});
  const auto& o = std::get<rtde::SetupOutputs>(r.rtde_sent.at(2));
  EXPECT_EQ(o.frequency_hz, 500.0);
  EXPECT_EQ(rtde::join_names(o.names),
            "timestamp,actual_q,actual_qd,actual_TCP_pose,actual_TCP_speed,target_speed_fraction,speed_scaling,"
            "runtime_state,robot_mode,safety_status_bits");
  r.rtde_in(rtde::SetupOutputsReply{1, {"DOUBLE", "VECTOR6D", "VECTOR6D", "VECTOR6D", "VECTOR6D", "DOUBLE", "DOUBLE",
                                        "UINT32", "INT32", "UINT32"}});
  EXPECT_EQ(rtde::join_names(std::get<rtde::SetupInputs>(r.rtde_sent.at(3)).names),
            "speed_slider_mask,speed_slider_fraction");
  r.rtde_in(rtde::SetupInputsReply{2, {"UINT32", "DOUBLE"}});
  EXPECT_TRUE(std::holds_alternative<rtde::Start>(r.rtde_sent.at(4)));
  EXPECT_EQ(r.fresh, 0);
  r.rtde_in(rtde::StartReply{true});
  EXPECT_EQ(r.s.link(S::Conn::kRtde), S::Link::kReady);
  EXPECT_EQ(r.fresh, 1);  // a new connection waits for the monitor's next command
  // STOP (start-up) is in force: the slider goes to 0.01 at once.
  r.rtde_sent.erase(r.rtde_sent.begin(), r.rtde_sent.begin() + 5);
  EXPECT_EQ(r.sliders(), std::vector<double>{0.01});
  // The dashboard is not up yet: that alone keeps the robot stopped.
  EXPECT_NE(r.s.fault().find("dashboard"), std::string::npos) << r.s.fault();
  r.run(r.s.on_connected(S::Conn::kDashboard, r.now));
  r.dash_in(std::string(db::kWelcome));
  EXPECT_EQ(r.dash(), (std::vector<std::string>{"is in remote control\n"}));
  r.dash_in("true");
  EXPECT_EQ(r.dash(), (std::vector<std::string>{"pause\n"}));  // STOP in force: pause
  r.dash_in("Pausing program");
  EXPECT_TRUE(r.s.paused_by_us());
  EXPECT_EQ(r.s.fault(), "");
}

TEST(UrSession, RefusedProtocolVersionIsAFaultAndReconnects) {
  Rig r;
  r.tick();
  r.run(r.s.on_connected(S::Conn::kRtde, r.now));
  r.rtde_in(rtde::ProtocolVersionReply{false});
  EXPECT_NE(r.s.fault().find("refused RTDE protocol version 2"), std::string::npos) << r.s.fault();
  EXPECT_EQ(r.closes, 1);
  EXPECT_EQ(r.s.link(S::Conn::kRtde), S::Link::kWaiting);
  r.now += r.cfg.reconnect_min_us;
  r.tick();
  EXPECT_EQ(r.connects_rtde, 2);
}

TEST(UrSession, SliderInUseKeepsTheRobotStopped) {
  Rig r;
  r.tick();
  r.run(r.s.on_connected(S::Conn::kRtde, r.now));
  r.rtde_in(rtde::ProtocolVersionReply{true});
  r.rtde_in(rtde::UrcontrolVersion{5, 11, 0, 0});
  r.rtde_in(rtde::SetupOutputsReply{1, {"DOUBLE", "VECTOR6D", "VECTOR6D", "VECTOR6D", "VECTOR6D", "DOUBLE", "DOUBLE",
                                        "UINT32", "INT32", "UINT32"}});
  r.rtde_in(rtde::SetupInputsReply{0, {"IN_USE", "IN_USE"}});
  EXPECT_NE(r.s.fault().find("speed slider owned by another RTDE client (IN_USE: speed_slider_mask, "
                             "speed_slider_fraction)"),
            std::string::npos)
      << r.s.fault();
  EXPECT_EQ(r.s.counter("rtde_setup_refused"), 1u);
  // The fault outlives the connection until a handshake succeeds; nothing but STOP meanwhile.
  r.command = cmd(CommandOp::kResume);
  r.now += 50'000;
  r.tick();
  EXPECT_NE(r.s.fault().find("IN_USE"), std::string::npos);
  EXPECT_FALSE(r.s.sent_slider());
  const auto h = ur_health(r.s, r.command, std::nullopt);
  EXPECT_EQ(h.level, HealthLevel::kError);
  EXPECT_NE(h.text.find("IN_USE"), std::string::npos);
}

TEST(UrSession, SlowSetsTheSliderStopPausesResumePlaysFirst) {
  Rig r;
  r.bring_up();
  r.dash_in("Pausing program");
  r.sliders();
  r.dash();
  r.command = cmd(CommandOp::kSlow, 0.2);
  r.tick();
  // Paused by us: play first, the slider waits at 0.01.
  EXPECT_EQ(r.dash(), std::vector<std::string>{"play\n"});
  EXPECT_TRUE(r.sliders().empty());
  r.dash_in("Starting program");
  EXPECT_EQ(r.sliders(), std::vector<double>{0.4});  // 0.2 / 0.5
  r.command = cmd(CommandOp::kSlow, 0.1);
  r.tick();
  EXPECT_EQ(r.sliders(), std::vector<double>{0.2});  // 0.1 / 0.5
  EXPECT_TRUE(r.dash().empty());
  r.command = cmd(CommandOp::kStop);
  r.tick();
  EXPECT_EQ(r.sliders(), std::vector<double>{0.01});
  EXPECT_EQ(r.dash(), std::vector<std::string>{"pause\n"});
  r.dash_in("Pausing program");
  r.command = cmd(CommandOp::kResume);
  r.tick();
  EXPECT_EQ(r.dash(), std::vector<std::string>{"play\n"});
  EXPECT_TRUE(r.sliders().empty());
  r.dash_in("Starting program");
  EXPECT_EQ(r.sliders(), std::vector<double>{1.0});
}

TEST(UrSession, DashboardRefusalKeepsTheRobotStopped) {
  Rig r;
  r.bring_up();
  r.dash_in("Pausing program");
  r.sliders();
  r.command = cmd(CommandOp::kResume);
  r.tick();
  r.dash();
  r.dash_in("Command is not allowed due to safety reasons, please switch robot to Remote Control mode and reconnect "
            "to port 29999.");
  EXPECT_NE(r.s.fault().find("not in remote control"), std::string::npos) << r.s.fault();
  EXPECT_EQ(r.s.counter("dashboard_refusals"), 1u);
  EXPECT_TRUE(r.sliders().empty());  // still 0.01
  EXPECT_EQ(*r.s.sent_slider(), 0.01);
  // Reconnected (the vendor says: reconnect after switching to remote), but play fails.
  r.now += r.cfg.reconnect_min_us;
  r.tick();
  r.run(r.s.on_connected(S::Conn::kDashboard, r.now));
  r.dash_in(std::string(db::kWelcome));
  r.dash_in("true");
  EXPECT_EQ(r.dash(), (std::vector<std::string>{"is in remote control\n", "play\n"}));
  r.dash_in("Failed to execute: play");
  EXPECT_NE(r.s.fault().find("dashboard refused 'play': Failed to execute: play"), std::string::npos) << r.s.fault();
  EXPECT_EQ(*r.s.sent_slider(), 0.01);
}

TEST(UrSession, ARefusalOutlivesTheReconnectUntilRemoteControlIsConfirmed) {
  Rig r;
  r.bring_up();
  r.dash_in("Pausing program");
  r.command = cmd(CommandOp::kResume);
  r.tick();
  r.dash_in(std::string(db::kNotAllowedPrefix) + ", please switch robot to Remote Control mode and reconnect to port "
            "29999.");
  r.sliders();
  r.now += r.cfg.reconnect_min_us;
  r.tick();
  r.run(r.s.on_connected(S::Conn::kDashboard, r.now));
  r.dash_in(std::string(db::kWelcome));
  // Connected again, the answer to the remote query pending: still stopped.
  EXPECT_NE(r.s.fault(), "");
  r.dash_in("false");
  EXPECT_NE(r.s.fault().find("not in remote control"), std::string::npos);
  EXPECT_TRUE(r.sliders().empty());
  EXPECT_EQ(*r.s.sent_slider(), 0.01);
}

TEST(UrSession, LocalControlAnswerIsAFault) {
  Rig r;
  r.tick();
  r.run(r.s.on_connected(S::Conn::kDashboard, r.now));
  r.dash_in(std::string(db::kWelcome));
  r.dash_in("false");
  EXPECT_NE(r.s.fault().find("not in remote control"), std::string::npos);
  EXPECT_EQ(r.s.link(S::Conn::kDashboard), S::Link::kWaiting);
}

TEST(UrSession, SafetyStopBitsAreAFaultWhileSet) {
  Rig r;
  r.bring_up();
  r.dash_in("Pausing program");
  r.command = cmd(CommandOp::kResume);
  r.tick();
  r.dash_in("Starting program");
  r.sliders();
  r.dash();
  auto a = r.arm(kHome);
  a.safety_status_bits = ur::safety_bit::kProtectiveStopped | ur::safety_bit::kStoppedDueToSafety;
  r.data(a);
  EXPECT_EQ(r.s.fault(), "arm safety system: protective stop");
  EXPECT_EQ(r.sliders(), std::vector<double>{0.01});
  EXPECT_EQ(r.dash(), std::vector<std::string>{"pause\n"});
  EXPECT_EQ(r.last_state->fault, "arm safety system: protective stop");
  r.dash_in("Failed to execute: pause");  // not harmless: the last sample said PLAYING
  EXPECT_NE(r.s.fault().find("refused 'pause'"), std::string::npos);
}

TEST(UrSession, StaleDataLosesTheLinkAndReconnects) {
  Rig r;
  r.bring_up();
  r.data(r.arm(kHome));
  EXPECT_EQ(r.published, 1);
  r.now += r.cfg.data_timeout_us + 1;
  r.tick();
  EXPECT_EQ(r.s.link(S::Conn::kRtde), S::Link::kWaiting);
  EXPECT_EQ(r.s.counter("rtde_timeouts"), 1u);
  EXPECT_NE(r.s.fault().find("no data package"), std::string::npos) << r.s.fault();
  r.now += r.cfg.reconnect_min_us;
  r.tick();
  EXPECT_EQ(r.connects_rtde, 2);
}

TEST(UrSession, NewRtdeConnectionDoesNotPlayBeforeTheGatesFreshCommand) {
  Rig r;
  r.bring_up();
  r.dash_in("Pausing program");
  r.command = cmd(CommandOp::kResume);
  r.tick();
  r.dash_in("Starting program");
  r.run(r.s.on_disconnected(S::Conn::kRtde, "reset by peer", r.now));
  r.tick();
  r.dash_in("Pausing program");
  r.dash();
  r.sliders();
  r.now += r.cfg.reconnect_min_us;
  r.tick();
  r.run(r.s.on_connected(S::Conn::kRtde, r.now));
  r.rtde_in(rtde::ProtocolVersionReply{true});
  r.rtde_in(rtde::UrcontrolVersion{5, 11, 0, 0});
  r.rtde_in(rtde::SetupOutputsReply{1, {"DOUBLE", "VECTOR6D", "VECTOR6D", "VECTOR6D", "VECTOR6D", "DOUBLE", "DOUBLE",
                                        "UINT32", "INT32", "UINT32"}});
  r.rtde_in(rtde::SetupInputsReply{2, {"UINT32", "DOUBLE"}});
  // START accepted: the old RESUME must not play before the caller's gate answered the
  // RequireFreshCommand (its next tick brings STOP until the monitor speaks again).
  r.run(r.s.on_bytes(S::Conn::kRtde, rtde::encode_reply(rtde::StartReply{true}), r.now));
  EXPECT_EQ(r.fresh, 2);
  EXPECT_TRUE(r.dash().empty());
  EXPECT_EQ(r.sliders(), std::vector<double>{0.01});
}

TEST(UrSession, ConnectionLossIsAFaultThenReconnects) {
  Rig r;
  r.bring_up();
  r.run(r.s.on_disconnected(S::Conn::kDashboard, "connection reset", r.now));
  EXPECT_NE(r.s.fault().find("connection reset"), std::string::npos);
  r.now += r.cfg.reconnect_min_us;
  r.tick();
  EXPECT_EQ(r.connects_dash, 2);
}

TEST(UrSession, NanInTheDataLatchesUntilReconnect) {
  Rig r;
  r.bring_up();
  auto a = r.arm(kHome);
  a.actual_qd[3] = std::numeric_limits<double>::quiet_NaN();
  r.data(a);
  EXPECT_EQ(r.s.fault(), "NaN in the controller's data");
  EXPECT_EQ(r.published, 0);
  r.data(r.arm(kHome));
  EXPECT_EQ(r.s.fault(), "NaN in the controller's data");  // latched
}

TEST(UrSession, StillPlayingAtSpeedAfterStopIsAFault) {
  Rig r;
  r.bring_up();
  r.dash_in("Pausing program");
  r.data(r.arm(kHome, 2, 1.0));  // at the start of STOP: within the budget
  EXPECT_EQ(r.s.fault(), "");
  r.now += r.cfg.stop_reaction_us + 1'000;
  r.data(r.arm(kHome, 2, 0.01));  // slider obeyed: slow enough
  EXPECT_EQ(r.s.fault(), "");
  r.data(r.arm(kHome, 2, 0.5));
  EXPECT_NE(r.s.fault().find("arm still PLAYING at speed_scaling 0.500"), std::string::npos) << r.s.fault();
}

TEST(UrSession, ModelMatchesTheArmAtZeroByHand) {
  // Hand value: a UR5e at q = 0 has its flange at (a2 + a3, -(d4 + d6), d1 - d5) =
  // (-0.8172, -0.2329, 0.0628) m in the DH base frame; the flange z axis points along -y
  // there, so ur5e.yaml's tool 0.15 m beyond it is at y = -0.2329 - 0.15 = -0.3829.
  Rig r;
  r.bring_up();
  ur::ArmState a = r.arm(Eigen::Matrix<double, 6, 1>::Zero());
  a.actual_tcp_pose = {-0.8172, -0.3829, 0.0628, 0, 0, 0};
  r.data(a);
  EXPECT_EQ(r.s.fault(), "");
  EXPECT_LT(r.s.model_position_error_m(), 1e-9);
  // The robot frame: the base stands 0.80 m up, so ROBOT_STATE says z = 0.8628.
  EXPECT_NEAR(r.last_state->state.tcp_xyz_m[2], 0.8628, 1e-9);
  // A model 2 cm off (e.g. the controller's TCP offset not the model's): ERROR + STOP.
  a.actual_tcp_pose[1] = -0.3629;
  r.data(a);
  EXPECT_NE(r.s.fault().find("robot model does not match the arm: TCP position off by 0.020 m"), std::string::npos)
      << r.s.fault();
  EXPECT_EQ(*r.s.sent_slider(), 0.01);
}

TEST(UrSession, ModelSpeedCheck) {
  // q = 0 with only the base joint turning at 1 rad/s: the TCP at (-0.8172, -0.3829) moves
  // with w x r = (0.3829, -0.8172, 0) m/s (w along the base z).
  Rig r;
  r.bring_up();
  ur::ArmState a = r.arm(Eigen::Matrix<double, 6, 1>::Zero());
  a.actual_qd[0] = 1.0;
  a.actual_tcp_speed = {0.3829, -0.8172, 0, 0, 0, 1};
  r.data(a);
  EXPECT_EQ(r.s.fault(), "");
  EXPECT_LT(r.s.model_speed_error_m_s(), 1e-9);
  a.actual_tcp_speed = {0.3829, -0.7172, 0, 0, 0, 1};  // 0.1 m/s off
  r.data(a);
  EXPECT_NE(r.s.fault().find("TCP speed off by 0.100 m/s"), std::string::npos) << r.s.fault();
}

TEST(UrSession, BadPackagesAreCountedNotFatalWhileStreaming) {
  Rig r;
  r.bring_up();
  // A data package of the wrong size for the recipe.
  r.rtde_in(rtde::DataPackage{1, std::string(10, '\0')});
  EXPECT_EQ(r.s.counter("rtde_decode_errors"), 1u);
  EXPECT_EQ(r.s.link(S::Conn::kRtde), S::Link::kReady);
  // A size of 2: the stream position is lost -> the connection closes.
  r.run(r.s.on_bytes(S::Conn::kRtde, std::string("\x00\x02\x55", 3), r.now));
  EXPECT_EQ(r.s.counter("rtde_framing_errors"), 1u);
  EXPECT_EQ(r.s.link(S::Conn::kRtde), S::Link::kWaiting);
}

TEST(UrSession, TheSliderIsWrittenAgainAtTheRefreshPeriodWhileItStaysTheSame) {
  // A program guarding its slider with rtde_set_watchdog pauses when no input
  // comes for the watchdog's period. Refresh every 40 ms (25 Hz): STOP's 0.01
  // again 40 ms after it was written, not at 39 ms; the session's next
  // deadline says when; the repeats count apart from the changes.
  UrSessionConfig c = Rig::make_cfg();
  c.slider_refresh_us = 40'000;
  Rig r(c);
  r.bring_up();
  EXPECT_EQ(r.sliders(), std::vector<double>{0.01});
  const TimeUs written = r.now;
  const auto updates = r.s.counter("slider_updates");
  ASSERT_TRUE(r.s.next_deadline_us());
  EXPECT_EQ(*r.s.next_deadline_us(), written + 40'000);
  r.now = written + 39'000;
  r.tick();
  EXPECT_TRUE(r.sliders().empty());
  r.now = written + 40'000;
  r.tick();
  EXPECT_EQ(r.sliders(), std::vector<double>{0.01});
  EXPECT_EQ(*r.s.next_deadline_us(), written + 80'000);
  EXPECT_EQ(r.s.counter("slider_refreshes"), 1u);
  EXPECT_EQ(r.s.counter("slider_updates"), updates);
  // Without a refresh period (the default) the same slider is written once.
  Rig once;
  once.bring_up();
  once.sliders();
  once.now += 500'000;
  once.tick();
  EXPECT_TRUE(once.sliders().empty());
  EXPECT_EQ(once.s.counter("slider_refreshes"), 0u);
}

}  // namespace
}  // namespace ssm::core
