// robot_bridge configuration, backend ur-rtde: the shipped UR config, the
// --backend override and the ur: keys' errors by key.
#include <gtest/gtest.h>

#include <fstream>

#include "robot_bridge/bridge_config.hpp"

namespace ssm::robot_bridge {
namespace {

const std::filesystem::path kSource = SSM_SOURCE_DIR;

std::string errors_of(const std::string& yaml) {
  const auto dir = std::filesystem::temp_directory_path() / "robot_bridge_config_ur_test";
  std::filesystem::create_directories(dir);
  const auto p = dir / "c.yaml";
  std::ofstream(p) << yaml;
  try {
    load_bridge_config(p);
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "";
}

const std::string kCommon =
    "  controller: {host: 127.0.0.1, port: 30004}\n"
    "  robot_model: " + (kSource / "config/robots/ur5e.yaml").string() + "\n"
    "  signing: {sender: robot_bridge, key_file: " + (kSource / "config/keys/demo_cell.key").string() + "}\n"
    "  command_input: {sender: ssm_monitor, key_files: [" + (kSource / "config/keys/demo_cell.key").string() + "]}\n";

TEST(BridgeConfigUr, ShippedUrConfigLoads) {
  const BridgeConfig cfg = load_bridge_config(kSource / "config/robot_bridge/ur5e_rtde.yaml");
  EXPECT_EQ(cfg.backend, Backend::kUrRtde);
  EXPECT_EQ(cfg.controller_port, 30004);
  EXPECT_EQ(cfg.ur.dashboard_port, 29999);
  EXPECT_EQ(cfg.ur.frequency_hz, 500.0);
  EXPECT_EQ(cfg.ur.programmed_speed_m_s, 0.25);
  EXPECT_EQ(cfg.ur.min_slider_fraction, 0.01);
  EXPECT_EQ(cfg.ur.stop_reaction_us, 500'000);
  EXPECT_EQ(cfg.ur.slider_refresh_hz, 25.0);
  const core::UrSessionConfig s = ur_session_config(cfg);
  EXPECT_EQ(s.slider_refresh_us, 40'000);   // 1 / 25 Hz
  EXPECT_EQ(s.dashboard_endpoint, "192.168.0.10:29999");
  EXPECT_EQ(s.connect_timeout_us, 1'000'000);
  EXPECT_EQ(s.model.dof(), 6);
}

TEST(BridgeConfigUr, BackendDefaultsToLineAndTheFlagWins) {
  BridgeConfig cfg = load_bridge_config(kSource / "config/robot_bridge/sim.yaml");
  EXPECT_EQ(cfg.backend, Backend::kLine);
  // sim.yaml has no ur: section and a 7-joint rail robot: --backend ur-rtde names both.
  try {
    override_backend(cfg, Backend::kUrRtde);
    FAIL() << "no error";
  } catch (const config::ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("ur: section"), std::string::npos) << what;
    EXPECT_NE(what.find("6-joint"), std::string::npos) << what;
  }
  BridgeConfig ur = load_bridge_config(kSource / "config/robot_bridge/ur5e_rtde.yaml");
  override_backend(ur, Backend::kLine);
  EXPECT_EQ(ur.backend, Backend::kLine);
  EXPECT_FALSE(parse_backend("ur"));
}

TEST(BridgeConfigUr, UrKeysAreValidatedByKey) {
  EXPECT_NE(errors_of("robot_bridge:\n  backend: ur-rtde\n" + kCommon).find("robot_bridge.ur"), std::string::npos);
  const std::string e = errors_of("robot_bridge:\n  backend: ur-rtde\n" + kCommon +
                                  "  ur: {frequency_hz: 900, programmed_speed_m_s: 0, min_slider_fraction: 0, "
                                  "slider_refresh_hz: -1, colour: red}\n");
  for (const char* key : {"ur.dashboard_port", "ur.frequency_hz", "ur.programmed_speed_m_s", "ur.min_slider_fraction",
                          "ur.slider_refresh_hz", "ur.colour"})
    EXPECT_NE(e.find(key), std::string::npos) << key << " in: " << e;
  EXPECT_NE(errors_of("robot_bridge:\n  backend: robot\n" + kCommon).find("neither line nor ur-rtde"),
            std::string::npos);
  EXPECT_EQ(errors_of("robot_bridge:\n  backend: ur-rtde\n" + kCommon +
                      "  ur: {dashboard_port: 29999, frequency_hz: 125, programmed_speed_m_s: 0.5}\n"),
            "");
}

}  // namespace
}  // namespace ssm::robot_bridge
