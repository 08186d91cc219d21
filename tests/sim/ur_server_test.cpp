// The simulated UR controller over real loopback TCP: its dashboard answers
// and acts on the program (and refuses motion in local control), and its RTDE
// server takes a client's speed slider, whose silence while the program plays
// trips the slider watchdog. The client side is written from the protocol's
// packages (core/devices/rtde.hpp), not from the bridge's session.
#include "ur_server.hpp"

#include <gtest/gtest.h>
#include <poll.h>
#include <unistd.h>

#include <string>
#include <vector>

#include "ssm/common/tcp.hpp"
#include "ssm/core/devices/rtde.hpp"
#include "ssm/core/devices/ur_dashboard.hpp"
#include "ssm/core/devices/ur_dashboard_emulator.hpp"
#include "tcp_test_client.hpp"

namespace ssm::sim {
namespace {

namespace rtde = core::rtde;

int test_port(int k) { return 41000 + static_cast<int>((::getpid() * 4) % 4000) + k; }

// The shipped UR5e scenario's robot on test ports.
core::RobotScenario ur_robot(bool remote_control, double watchdog_hz) {
  core::Scenario sc = core::load_scenario(std::string(SSM_SOURCE_DIR) + "/config/scenarios/ur5e_front_1.0.yaml");
  sc.robot.ur.rtde_port = test_port(0);
  sc.robot.ur.dashboard_port = test_port(1);
  sc.robot.ur.remote_control = remote_control;
  sc.robot.ur.slider_watchdog_hz = watchdog_hz;
  sc.robot.ur.start_playing = true;
  return sc.robot;
}

common::TcpConnection connect_to(UrServer& server, int port, double t_s) {
  common::TcpStatus st;
  common::TcpConnection c = test::connect_to(port, &st);
  EXPECT_EQ(st.code, common::TcpStatus::Code::kOk) << st.error;
  server.service(t_s);   // accepts (and greets, on the dashboard)
  return c;
}

// Sends `bytes`, lets the server serve them at t_s, returns what came back within 200 ms.
std::string exchange(UrServer& server, common::TcpConnection& c, const std::string& bytes, double t_s) {
  if (!bytes.empty()) {
    EXPECT_TRUE(c.send(bytes).ok());
  }
  std::string got;
  for (int i = 0; i < 20; ++i) {
    server.service(t_s);
    pollfd p{c.fd(), POLLIN, 0};
    if (::poll(&p, 1, 10) > 0) c.read_available(got);
    if (!got.empty() && got.back() == '\n') break;        // a dashboard line
    const auto byte = [&](std::size_t i) { return static_cast<std::size_t>(static_cast<unsigned char>(got[i])); };
    if (got.size() >= rtde::kHeaderBytes && 256 * byte(0) + byte(1) <= got.size()) break;   // a whole RTDE package
  }
  return got;
}

TEST(UrServer, TheDashboardAnswersAndPausesTheProgram) {
  UrServer server(ur_robot(true, 0.0), "127.0.0.1", 0.0);
  common::TcpConnection dash = connect_to(server, test_port(1), 0.0);
  EXPECT_EQ(exchange(server, dash, "", 0.0), std::string(core::ur_dashboard::kWelcome) + "\n");
  EXPECT_EQ(exchange(server, dash, "programState\n", 0.1), "PLAYING ssm_pick_place.urp\n");
  EXPECT_EQ(exchange(server, dash, "pause\n", 0.2), "Pausing program\n");
  server.update(1.0);
  EXPECT_EQ(server.outputs().runtime_state, core::ArmRuntimeState::kPaused);
  EXPECT_EQ(exchange(server, dash, "programState\n", 1.0), "PAUSED ssm_pick_place.urp\n");
  EXPECT_EQ(server.stats().dashboard_connections, 1u);
  EXPECT_EQ(server.stats().dashboard_commands, 3u);
  EXPECT_EQ(server.stats().dashboard_refused, 0u);
}

TEST(UrServer, InLocalControlTheDashboardRefusesToMoveTheArm) {
  UrServer server(ur_robot(false, 0.0), "127.0.0.1", 0.0);
  common::TcpConnection dash = connect_to(server, test_port(1), 0.0);
  exchange(server, dash, "", 0.0);   // the greeting
  EXPECT_EQ(exchange(server, dash, "pause\n", 0.1), std::string(core::ur::kLocalModeRefusal) + "\n");
  EXPECT_EQ(exchange(server, dash, "robotmode\n", 0.1), "Robotmode: RUNNING\n");   // queries still answer
  server.update(1.0);
  EXPECT_EQ(server.outputs().runtime_state, core::ArmRuntimeState::kPlaying);
  EXPECT_EQ(server.stats().dashboard_refused, 1u);
}

// The one package in `bytes` (a reply), decoded.
rtde::FromController reply_of(const std::string& bytes) {
  rtde::Framer f;
  f.feed(bytes);
  const auto ev = f.next();
  EXPECT_TRUE(ev && std::holds_alternative<rtde::Frame>(*ev));
  const auto d = rtde::decode_from_controller(std::get<rtde::Frame>(*ev));
  EXPECT_TRUE(std::holds_alternative<rtde::FromController>(d));
  return std::get<rtde::FromController>(d);
}

TEST(UrServer, ASilentSliderTripsTheWatchdogOnlyOncePlayingAndAfterItsPeriod) {
  // Watchdog at 10 Hz (0.1 s): none before the first slider input (0.5 s
  // without one), then an input at 0.55 s and none after: at 0.60 s (0.05 s
  // since) the program still plays, at 0.70 s (0.15 s since) it is paused.
  UrServer server(ur_robot(true, 10.0), "127.0.0.1", 0.0);
  common::TcpConnection c = connect_to(server, test_port(0), 0.0);
  const auto version = reply_of(exchange(server, c, rtde::encode(rtde::RequestProtocolVersion{2}), 0.0));
  ASSERT_TRUE(std::holds_alternative<rtde::ProtocolVersionReply>(version));
  EXPECT_TRUE(std::get<rtde::ProtocolVersionReply>(version).accepted);
  const std::vector<std::string> names{"speed_slider_mask", "speed_slider_fraction"};
  const auto setup = reply_of(exchange(server, c, rtde::encode(rtde::SetupInputs{names}), 0.0));
  ASSERT_TRUE(std::holds_alternative<rtde::SetupInputsReply>(setup));
  const auto& granted = std::get<rtde::SetupInputsReply>(setup);
  EXPECT_EQ(granted.types, (std::vector<std::string>{"UINT32", "DOUBLE"}));
  const auto recipe = rtde::recipe_from_reply(names, granted.recipe_id, granted.types);
  ASSERT_TRUE(std::holds_alternative<rtde::Recipe>(recipe)) << std::get<std::string>(recipe);
  const auto start = reply_of(exchange(server, c, rtde::encode(rtde::Start{}), 0.0));
  ASSERT_TRUE(std::holds_alternative<rtde::StartReply>(start));
  EXPECT_TRUE(std::get<rtde::StartReply>(start).accepted);

  server.update(0.5);   // no slider input yet: the watchdog is not armed
  EXPECT_EQ(server.outputs().runtime_state, core::ArmRuntimeState::kPlaying);
  const auto data = rtde::encode_data(std::get<rtde::Recipe>(recipe), {std::uint32_t{1}, 0.5});
  ASSERT_TRUE(std::holds_alternative<rtde::DataPackage>(data));
  exchange(server, c, rtde::encode(std::get<rtde::DataPackage>(data)), 0.55);
  EXPECT_EQ(server.stats().slider_commands, 1u);
  server.update(0.60);
  EXPECT_EQ(server.stats().watchdog_pauses, 0u);
  EXPECT_EQ(server.outputs().runtime_state, core::ArmRuntimeState::kPlaying);
  server.update(0.70);
  EXPECT_EQ(server.stats().watchdog_pauses, 1u);
  server.update(2.0);
  EXPECT_EQ(server.outputs().runtime_state, core::ArmRuntimeState::kPaused);
  EXPECT_EQ(server.stats().rtde_bad_packages, 0u);
}

}  // namespace
}  // namespace ssm::sim
