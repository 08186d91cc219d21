#pragma once
// The ssm_monitor configuration file: one `ssm_monitor:` mapping holding the
// decision keys of core/safety/monitor_config.hpp and the process keys below (schema
// in ssm_monitor/README.md). Every problem is listed by key path at start-up.
#include <filesystem>
#include <string>

#include "ssm/common/signed_channel.hpp"
#include "ssm/core/base/message_auth.hpp"
#include "ssm/core/base/config.hpp"
#include "ssm/core/safety/monitor_config.hpp"
#include "ssm/core/base/time.hpp"

namespace ssm::monitor {

struct Channels {
  std::string tracks = "TRACKS";
  std::string robot_circles = "ROBOT_CIRCLES";
  std::string occlusion = "OCCLUSION";
  std::string command = "SSM_COMMAND";
  std::string status = "SSM_STATUS";
  std::string health = "HEALTH";
};

struct MonitorSettings {
  std::filesystem::path source;
  core::MonitorConfig decision;
  Channels channels;
  std::filesystem::path key_file;
  core::AuthKey key{};
  std::string sender = "ssm_monitor";     // ssm_command_t.sender, the bridge's monitor_sender
  // The one accepted sender and key files of each input, with the age window
  // and clock-skew bound of `auth:` (docs/authentication.md, docs/time.md).
  common::InputAuth tracks_auth, robot_auth, occlusion_auth;
  core::DurationUs heartbeat_period_us = 50'000;   // 20 Hz
  core::DurationUs decision_period_us = 10'000;    // timer decisions between inputs (staleness)
  double health_rate_hz = 2.0;
  bool publish_status = true;
};

// Reads and validates; throws config::ConfigError listing every problem.
MonitorSettings read_monitor_settings(const YAML::Node& root, const std::filesystem::path& file);
MonitorSettings load_monitor_settings(const std::filesystem::path& file);

}  // namespace ssm::monitor
