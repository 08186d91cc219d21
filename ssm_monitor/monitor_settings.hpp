#pragma once
// The ssm_monitor configuration file: one `ssm_monitor:` mapping holding the
// decision keys of core/safety/monitor_config.hpp and the process keys below,
// each section one table (ssm/core/base/config_table.hpp) from which the
// reading, the unknown-key check and the schema in ssm_monitor/README.md come.
// Every problem is listed by key path at start-up.
#include <filesystem>
#include <string>

#include "ssm/common/signed_channel.hpp"
#include "ssm/core/base/config.hpp"
#include "ssm/core/base/message_auth.hpp"
#include "ssm/core/base/time.hpp"
#include "ssm/core/safety/monitor_config.hpp"

namespace ssm::monitor {

struct Channels {
  std::string tracks = "TRACKS";
  std::string robot_circles = "ROBOT_CIRCLES";
  std::string occlusion = "OCCLUSION";
  std::string command = "SSM_COMMAND";
  std::string status = "SSM_STATUS";
  std::string health = "HEALTH";
};

// `auth:`, shared by every input (docs/authentication.md, docs/time.md).
struct AuthWindow {
  double max_age_s = 0.0;
  double max_future_s = 0.0;
  double max_clock_skew_s = 0.0;
  double skew_window_s = 2.0;
};

struct MonitorSettings {
  std::filesystem::path source;
  core::MonitorConfig decision;
  Channels channels;
  std::filesystem::path key_file;
  core::AuthKey key{};
  std::string sender = "ssm_monitor";  // ssm_command_t.sender, the bridge's monitor_sender
  AuthWindow auth;
  // The one accepted sender and key files of each input, with auth's window.
  common::InputAuth tracks_auth, robot_auth, occlusion_auth;
  double heartbeat_hz = 20.0;       // the bridge's watchdog (100 ms) wants at least two heartbeats in it
  double decision_period_s = 0.01;  // timer decisions between inputs (staleness)
  double health_rate_hz = 2.0;
  bool publish_status = true;

  core::DurationUs heartbeat_period_us() const { return core::s_to_us(1.0 / heartbeat_hz); }
  core::DurationUs decision_period_us() const { return core::s_to_us(decision_period_s); }
};

// Reads and validates; throws config::ConfigError listing every problem.
MonitorSettings read_monitor_settings(const YAML::Node& root, const std::filesystem::path& file);
MonitorSettings load_monitor_settings(const std::filesystem::path& file);

// The keys of the `ssm_monitor:` mapping as a markdown table (ssm_monitor
// --print-schema); ssm_monitor/README.md holds it, a test keeps them equal.
std::string monitor_settings_schema();

}  // namespace ssm::monitor
