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
  EXPECT_EQ(cfg.monitor_sender(), "ssm_monitor");
  EXPECT_EQ(cfg.command_input.keys.size(), 1u);
  EXPECT_EQ(cfg.command_input.max_age_us, 500'000);
  EXPECT_EQ(cfg.command_input.max_future_us, 200'000);
  EXPECT_EQ(cfg.signing.sender, "robot_bridge");
  EXPECT_EQ(cfg.model.name, "rail7");
  EXPECT_EQ(cfg.model.dof(), 7);
  EXPECT_EQ(cfg.command_timeout_us, 100'000);
  EXPECT_EQ(cfg.heartbeat_period_us, 50'000);
  EXPECT_EQ(cfg.instance, "rail7");
  EXPECT_EQ(cfg.signing.key_file.filename(), "demo_cell.key");
  // The command input accepts the same cell key the bridge signs with.
  EXPECT_EQ(cfg.command_input.keys.front(), cfg.signing.key);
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
                               "  command_input: {sender: '', key_files: [nokey.key, a.key, b.key]}\n"
                               "  command_timeout_s: -1\n"
                               "  auth: {max_age_s: 0}\n"
                               "  colour: blue\n");
  try {
    load_bridge_config(file);
    FAIL() << "no error";
  } catch (const config::ConfigError& e) {
    const std::string what = e.what();
    for (const char* key : {"controller.host", "controller.port", "robot_model", "command_input.sender",
                            "command_input.key_files", "command_timeout_s", "auth.max_age_s", "colour", "signing"})
      EXPECT_NE(what.find(key), std::string::npos) << key << " missing in: " << what;
  }
}

TEST(BridgeConfig, KeyFilesAreCheckedOneByOne) {
  const auto dir = std::filesystem::temp_directory_path() / "robot_bridge_config_test";
  std::filesystem::create_directories(dir);
  const auto good = dir / "good.key";
  std::ofstream(good) << std::string(64, 'a') << "\n";
  std::filesystem::permissions(good, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
  const auto open = dir / "open.key";
  std::ofstream(open) << std::string(64, 'b') << "\n";
  std::filesystem::permissions(open, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write |
                                         std::filesystem::perms::others_read);
  const auto file = write_temp("keys.yaml",
                               "robot_bridge:\n"
                               "  controller: {host: 127.0.0.1, port: 30002}\n"
                               "  robot_model: " + (kSource / "config/robots/rail7.yaml").string() + "\n"
                               "  signing: {sender: robot_bridge, key_file: " + open.string() + "}\n"
                               "  command_input: {sender: ssm_monitor, key_files: [" + good.string() + ", missing.key]}\n");
  try {
    load_bridge_config(file);
    FAIL() << "no error";
  } catch (const config::ConfigError& e) {
    const std::string what = e.what();
    for (const char* key : {"signing.key_file", "command_input.key_files[1]"})
      EXPECT_NE(what.find(key), std::string::npos) << key << " missing in: " << what;
    EXPECT_EQ(what.find("key_files[0]"), std::string::npos) << what;
  }
  // Two good keys: a key changeover, both accepted.
  const auto file2 = write_temp("keys2.yaml",
                                "robot_bridge:\n"
                                "  controller: {host: 127.0.0.1, port: 30002}\n"
                                "  robot_model: " + (kSource / "config/robots/rail7.yaml").string() + "\n"
                                "  signing: {sender: robot_bridge, key_file: " + good.string() + "}\n"
                                "  command_input: {sender: ssm_monitor, key_files: [" + good.string() + ", " +
                                    (kSource / "config/keys/demo_cell.key").string() + "]}\n");
  const BridgeConfig cfg = load_bridge_config(file2);
  EXPECT_EQ(cfg.command_input.keys.size(), 2u);
}

}  // namespace
}  // namespace ssm::robot_bridge
