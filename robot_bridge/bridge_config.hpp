#pragma once
// robot_bridge configuration (YAML, validated at start-up, every problem
// listed by key). Schema in robot_bridge/README.md:
//
//   robot_bridge:
//     controller: {host: 127.0.0.1, port: 30002}
//     robot_model: ../robots/rail7.yaml     # or  cell: ../cells/nist_testbed.yaml (its robot.model)
//     signing: {sender: robot_bridge, key_file: ../keys/demo_cell.key}          # ROBOT_STATE, ROBOT_CIRCLES
//     command_input: {sender: ssm_monitor, key_files: [../keys/demo_cell.key]}  # SSM_COMMAND
//     ... optional timing keys with the defaults below
#include <filesystem>
#include <optional>
#include <string>

#include "ssm/common/auth_config.hpp"
#include "ssm/common/signed_channel.hpp"
#include "ssm/core/base/config.hpp"
#include "ssm/core/cell/robot_model.hpp"
#include "ssm/core/base/time.hpp"
#include "ssm/core/cell/velocity_filter.hpp"
#include "ssm/core/devices/controller_session.hpp"
#include "ssm/core/devices/ur_session.hpp"

namespace ssm::robot_bridge {

struct Channels {
  std::string command = "SSM_COMMAND";
  std::string state = "ROBOT_STATE";
  std::string circles = "ROBOT_CIRCLES";
  std::string health = "HEALTH";
};

// Which controller the bridge talks to: the line protocol of PROTOCOL.md
// (one TCP connection), or a Universal Robots controller over RTDE and the
// dashboard server (two; docs/robots/ur_rtde.md).
enum class Backend { kLine, kUrRtde };
const char* to_string(Backend b);  // "line", "ur-rtde"
std::optional<Backend> parse_backend(std::string_view s);

// `ur:` (backend ur-rtde only).
struct UrConfig {
  int dashboard_port = 0;             // required (29999 on a real controller)
  double frequency_hz = 0.0;          // required: 125 (CB3) or 500 (e-Series)
  double programmed_speed_m_s = 0.0;  // required: the program's TCP speed at slider 1
  double min_slider_fraction = 0.01;
  double slider_refresh_hz = 25.0;    // the slider written again at least this often (0: on change only)
  core::DurationUs data_timeout_us = 100'000;
  core::DurationUs dashboard_timeout_us = 1'000'000;
  core::DurationUs stop_reaction_us = 500'000;
  double model_position_tolerance_m = 0.01;
  double model_speed_tolerance_m_s = 0.05;
};

struct BridgeConfig {
  std::filesystem::path source;  // the file it came from (for messages)
  Backend backend = Backend::kLine;
  UrConfig ur;
  std::string controller_host;
  int controller_port = 0;
  std::filesystem::path robot_model_file;
  core::RobotModel model;
  common::SigningConfig signing;  // what ROBOT_STATE and ROBOT_CIRCLES are signed with
  // SSM_COMMAND: the monitor's sender name, its key(s); the age window from
  // `auth` (max_age 0.5 s; max_skew 0.2 s = max_future and the clock-skew bound).
  common::InputAuth command_input;
  const std::string& monitor_sender() const { return command_input.sender; }
  Channels channels;
  core::DurationUs heartbeat_period_us = 50'000;
  core::DurationUs command_timeout_us = 100'000;
  core::DurationUs restriction_hold_us = 1'000'000;
  core::VelocityFilterParams velocity;          // tau 0.02 s, max_gap 0.5 s
  core::DurationUs ack_timeout_us = 100'000;
  core::DurationUs controller_timeout_us = 500'000;
  core::DurationUs reconnect_min_us = 100'000;
  core::DurationUs reconnect_max_us = 2'000'000;
  double health_rate_hz = 2.0;
  std::string instance;  // HEALTH instance; default the robot model's name
  std::string default_instance;  // what instance defaults to (the model's name)
};

// Reads the `robot_bridge` mapping of `root`; relative paths resolve against
// `file`. Every problem goes into `errors`.
BridgeConfig read_bridge_config(const YAML::Node& root, const std::filesystem::path& file,
                                config::Errors& errors);

// The robot model file named by a cell config's or scenario's `robot.model`,
// resolved next to that file (then in the cwd). Nothing, with `error`, when
// the file cannot be read or has no robot.model.
std::optional<std::filesystem::path> robot_model_of_cell(const std::filesystem::path& cell_file, std::string& error);

// --cell FILE: replaces cfg's robot model by the one FILE names. Throws
// config::ConfigError naming the file and the problem.
void override_robot_model(BridgeConfig& cfg, const std::filesystem::path& cell_file);

// The controller link's values (core::ControllerSession).
core::ControllerSessionConfig session_config(const BridgeConfig& cfg);

// The UR controller's values (core::UrSession).
core::UrSessionConfig ur_session_config(const BridgeConfig& cfg);

// --backend: replaces the config's backend and re-checks what depends on it.
// Throws config::ConfigError naming the problem.
void override_backend(BridgeConfig& cfg, Backend b);

// Loads and validates a file; throws config::ConfigError listing every problem.
BridgeConfig load_bridge_config(const std::filesystem::path& file);

}  // namespace ssm::robot_bridge
