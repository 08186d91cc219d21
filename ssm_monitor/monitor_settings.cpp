#include "ssm_monitor/monitor_settings.hpp"

#include <algorithm>
#include <cmath>

namespace ssm::monitor {

namespace {

const std::vector<std::string>& process_keys() {
  static const std::vector<std::string> keys = {"key_file",       "sender",         "channels",
                                                "heartbeat_hz",   "decision_period_s",
                                                "health_rate_hz", "publish_status"};
  return keys;
}

void read_channel(const config::Reader& c, const char* key, std::string& out) {
  if (!c.has(key)) return;  // default channel name
  out = c.text(key);
  if (out.empty()) c.problem(key, "must not be empty");
}

}  // namespace

MonitorSettings read_monitor_settings(const YAML::Node& root, const std::filesystem::path& file) {
  MonitorSettings s;
  s.source = file;
  config::Errors errors;
  const config::Reader top(root, "", errors);
  top.reject_unknown({"ssm_monitor"});
  const config::Reader r = top.child("ssm_monitor");
  if (r.valid()) {
    // Unknown keys: the decision's and the process's keys share the mapping.
    for (const auto& kv : r.node()) {
      const std::string k = kv.first.as<std::string>("");
      const auto& dk = core::monitor_config_keys();
      const auto& pk = process_keys();
      if (std::find(dk.begin(), dk.end(), k) == dk.end() && std::find(pk.begin(), pk.end(), k) == pk.end())
        r.problem(k, "unknown key");
    }
    s.decision = core::read_monitor_config(r);

    const std::string key_file = r.text("key_file");
    if (!key_file.empty()) {
      s.key_file = config::resolve_path(file, key_file);
      std::string error;
      if (const auto key = core::load_key_file(s.key_file, error)) s.key = *key;
      else r.problem("key_file", error);
    } else if (r.has("key_file")) {
      r.problem("key_file", "must not be empty");
    }
    s.sender = r.text_or("sender", "ssm_monitor");
    if (s.sender.empty()) r.problem("sender", "must not be empty");

    if (r.has("channels")) {
      const config::Reader c = r.child("channels");
      c.reject_unknown({"tracks", "robot_circles", "occlusion", "command", "status", "health"});
      read_channel(c, "tracks", s.channels.tracks);
      read_channel(c, "robot_circles", s.channels.robot_circles);
      read_channel(c, "occlusion", s.channels.occlusion);
      read_channel(c, "command", s.channels.command);
      read_channel(c, "status", s.channels.status);
      read_channel(c, "health", s.channels.health);
    }
    // The bridge's watchdog (default 100 ms) wants at least two heartbeats in it.
    const double hb_hz = r.number_or("heartbeat_hz", 20.0);
    r.require_range("heartbeat_hz", hb_hz, 10.0, 1000.0);
    if (hb_hz > 0 && std::isfinite(hb_hz)) s.heartbeat_period_us = core::s_to_us(1.0 / hb_hz);
    const double dp = r.number_or("decision_period_s", 0.01);
    r.require_range("decision_period_s", dp, 0.001, 0.05);
    if (std::isfinite(dp)) s.decision_period_us = core::s_to_us(dp);
    s.health_rate_hz = r.number_or("health_rate_hz", 2.0);
    r.require_range("health_rate_hz", s.health_rate_hz, 1.0, 10.0);
    s.publish_status = r.flag_or("publish_status", true);

    if (errors.empty())
      if (const std::string bad = core::validate(s.decision); !bad.empty()) r.problem("", bad);
  }
  if (!errors.empty()) throw config::ConfigError(file.string(), std::move(errors));
  return s;
}

MonitorSettings load_monitor_settings(const std::filesystem::path& file) {
  config::Errors errors;
  const auto root = config::load_yaml_file(file, errors);
  if (!root) throw config::ConfigError(file.string(), std::move(errors));
  return read_monitor_settings(*root, file);
}

}  // namespace ssm::monitor
