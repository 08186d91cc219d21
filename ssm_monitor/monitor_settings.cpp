#include "ssm_monitor/monitor_settings.hpp"

#include "ssm/common/auth_config.hpp"
#include "ssm/core/base/key_file.hpp"
#include "ssm/core/safety/monitor_failsafe.hpp"

#include <algorithm>
#include <cmath>

namespace ssm::monitor {

namespace {

const std::vector<std::string>& process_keys() {
  static const std::vector<std::string> keys = {"key_file",       "sender",         "channels", "inputs", "auth",
                                                "heartbeat_hz",   "decision_period_s",
                                                "health_rate_hz", "publish_status"};
  return keys;
}

void read_channel(const config::Reader& c, const char* key, std::string& out) {
  if (!c.has(key)) return;  // default channel name
  out = c.text(key);
  if (out.empty()) c.problem(key, "must not be empty");
}

// inputs: {tracks: {sender, key_files}, robot_circles: {...}, occlusion: {...}}
// auth: {max_age_s, max_future_s, max_clock_skew_s}: shared by the inputs.
void read_input_auths(const config::Reader& r, const std::filesystem::path& file, MonitorSettings& s) {
  const config::Reader a = r.child("auth");
  common::InputAuth window;
  if (a.valid()) {
    a.reject_unknown({"max_age_s", "max_future_s", "max_clock_skew_s", "skew_window_s"});
    const double age = a.number("max_age_s"), future = a.number("max_future_s"), skew = a.number("max_clock_skew_s");
    const double skew_window = a.number_or("skew_window_s", 2.0);
    a.require_range("max_age_s", age, 0.01, 3600.0);
    a.require_range("max_future_s", future, 0.0, 60.0);
    a.require_range("max_clock_skew_s", skew, 0.0, 60.0);
    a.require_range("skew_window_s", skew_window, 0.1, 60.0);
    if (std::isfinite(age) && std::isfinite(future) && std::isfinite(skew) && std::isfinite(skew_window)) {
      window.max_age_us = core::s_to_us(age);
      window.max_future_us = core::s_to_us(future);
      window.max_clock_skew_us = core::s_to_us(skew);
      window.skew_window_us = core::s_to_us(skew_window);
    }
  }
  const config::Reader in = r.child("inputs");
  if (!in.valid()) return;
  in.reject_unknown({"tracks", "robot_circles", "occlusion"});
  const auto read_one = [&](const char* key, common::InputAuth& out, bool required) {
    if (!required && !in.has(key)) return;
    out = common::read_input_auth(in.child(key), file);
    out.max_age_us = window.max_age_us;
    out.max_future_us = window.max_future_us;
    out.max_clock_skew_us = window.max_clock_skew_us;
    out.skew_window_us = window.skew_window_us;
  };
  read_one("tracks", s.tracks_auth, true);
  read_one("robot_circles", s.robot_auth, true);
  read_one("occlusion", s.occlusion_auth, core::needs_occlusion(s.decision));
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
    read_input_auths(r, file, s);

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
