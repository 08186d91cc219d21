// robot_bridge configuration: the shipped sim.yaml, --cell, and errors by key.
#include "robot_bridge/bridge_config.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace ssm::robot_bridge {
namespace {

const std::filesystem::path kSource = SSM_SOURCE_DIR;

std::filesystem::path write_temp(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "robot_bridge_config_test";
  std::filesystem::create_directories(dir);
  const auto p = dir / name;
  std::ofstream(p) << text;
  return p;
}

TEST(BridgeConfig, ShippedSimConfigLoads) {
  const BridgeConfig cfg = load_bridge_config(kSource / "config/robot_bridge/sim.yaml");
  EXPECT_EQ(cfg.controller_host, "127.0.0.1");
  EXPECT_EQ(cfg.controller_port, 30002);
  EXPECT_EQ(cfg.monitor_sender, "ssm_monitor");
  EXPECT_EQ(cfg.model.name, "rail7");
  EXPECT_EQ(cfg.model.dof(), 7);
  EXPECT_EQ(cfg.command_timeout_us, 100'000);
  EXPECT_EQ(cfg.heartbeat_period_us, 50'000);
  EXPECT_EQ(cfg.instance, "rail7");
  EXPECT_EQ(cfg.key_file.filename(), "demo_cell.key");
}

TEST(BridgeConfig, CellOverrideTakesTheScenariosRobotModel) {
  BridgeConfig cfg = load_bridge_config(kSource / "config/robot_bridge/sim.yaml");
  cfg.model = {};
  override_robot_model(cfg, kSource / "config/scenarios/test_standing.yaml");
  EXPECT_EQ(cfg.model.name, "rail7");
  EXPECT_EQ(cfg.model.dof(), 7);
  EXPECT_EQ(cfg.robot_model_file.filename(), "rail7.yaml");
  override_robot_model(cfg, kSource / "config/cells/nist_testbed.yaml");
  EXPECT_EQ(cfg.model.name, "rail7");
}

TEST(BridgeConfig, CellWithoutRobotModelIsAnError) {
  const auto cell = write_temp("norobot.yaml", "cell: {name: x}\n");
  BridgeConfig cfg;
  try {
    override_robot_model(cfg, cell);
    FAIL() << "no error";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("robot.model"), std::string::npos) << e.what();
  }
  EXPECT_THROW(override_robot_model(cfg, "/nonexistent/cell.yaml"), config::ConfigError);
}

TEST(BridgeConfig, EveryProblemIsListedByKey) {
  const auto file = write_temp("bad.yaml",
                               "robot_bridge:\n"
                               "  controller: {host: '', port: 70000}\n"
                               "  robot_model: nowhere.yaml\n"
                               "  key_file: nokey.key\n"
                               "  command_timeout_s: -1\n"
                               "  colour: blue\n");
  try {
    load_bridge_config(file);
    FAIL() << "no error";
  } catch (const config::ConfigError& e) {
    const std::string what = e.what();
    for (const char* key : {"controller.host", "controller.port", "robot_model", "key_file", "command_timeout_s",
                            "colour", "monitor_sender"})
      EXPECT_NE(what.find(key), std::string::npos) << key << " missing in: " << what;
  }
}

}  // namespace
}  // namespace ssm::robot_bridge
