#include "ssm_monitor/monitor_settings.hpp"

#include <cmath>
#include <memory>

#include "ssm/common/auth_config.hpp"
#include "ssm/core/base/config_table.hpp"
#include "ssm/core/base/key_file.hpp"
#include "ssm/core/safety/monitor_failsafe.hpp"

namespace ssm::monitor {

namespace {

using config::Range;
using config::Reader;
using S = MonitorSettings;
using Table = config::Table<S>;

// inputs.<key>: {sender, key_files} (common/auth_config.hpp); needed only when `required` says so.
Table::Custom input(std::string key, common::InputAuth S::*member, std::string need, bool (*required)(const S&)) {
  return {key, "{sender, key_files: [1 or 2 files]}", std::move(need), "",
          "the one accepted sender and its key files (two during a key changeover)",
          [key, member, required](const Reader& r, S& s) {
            if (!required(s) && !r.has(key)) return;
            s.*member = common::read_input_auth(r.child(key), s.source);
          }};
}

Table::Custom key_file() {
  return {"key_file", "file name", "required", "",
          "key that signs SSM_COMMAND (64 hex digits, owner-only file), relative to this file",
          [](const Reader& r, S& s) {
            const std::string name = r.text("key_file");
            if (name.empty()) {
              if (r.has("key_file")) r.problem("key_file", "must not be empty");
              return;
            }
            s.key_file = config::resolve_path(s.source, name);
            std::string error;
            if (const auto key = core::load_key_file(s.key_file, error)) s.key = *key;
            else r.problem("key_file", error);
          }};
}

// Every input gets the shared window (a non-finite value is a problem already).
void apply_auth_window(S& s) {
  const AuthWindow& w = s.auth;
  if (!std::isfinite(w.max_age_s) || !std::isfinite(w.max_future_s) || !std::isfinite(w.max_clock_skew_s) ||
      !std::isfinite(w.skew_window_s))
    return;
  for (common::InputAuth* in : {&s.tracks_auth, &s.robot_auth, &s.occlusion_auth}) {
    in->max_age_us = core::s_to_us(w.max_age_s);
    in->max_future_us = core::s_to_us(w.max_future_s);
    in->max_clock_skew_us = core::s_to_us(w.max_clock_skew_s);
    in->skew_window_us = core::s_to_us(w.skew_window_s);
  }
}

std::shared_ptr<const Table> make_table() {
  auto channels = std::make_shared<config::Table<Channels>>();
  channels->text_or("tracks", &Channels::tracks, "track_list_t in (`--tracks-channel` overrides)")
      .text_or("robot_circles", &Channels::robot_circles, "robot_circles_t in")
      .text_or("occlusion", &Channels::occlusion, "occlusion_map_t in")
      .text_or("command", &Channels::command, "ssm_command_t out")
      .text_or("status", &Channels::status, "ssm_status_t out")
      .text_or("health", &Channels::health, "health_t out");
  auto auth = std::make_shared<config::Table<AuthWindow>>();
  auth->number("max_age_s", &AuthWindow::max_age_s, Range::closed(0.01, 3600.0),
               "an input utime older than now - this is rejected (2.0 in the NIST config)")
      .number("max_future_s", &AuthWindow::max_future_s, Range::closed(0.0, 60.0),
              "... or newer than now + this (0.2)")
      .number("max_clock_skew_s", &AuthWindow::max_clock_skew_s, Range::closed(0.0, 60.0),
              "a sender's clock ahead by more stops the robot (0.05)")
      .number_or("skew_window_s", &AuthWindow::skew_window_s, Range::closed(0.1, 60.0),
                 "sliding window of the clock-skew estimate");
  auto inputs = std::make_shared<Table>();
  const auto always = [](const S&) { return true; };
  inputs->custom(input("tracks", &S::tracks_auth, "required", always))
      .custom(input("robot_circles", &S::robot_auth, "required", always))
      .custom(input("occlusion", &S::occlusion_auth, "required unless `occlusion.policy` is `ignore`",
                    [](const S& s) { return core::needs_occlusion(s.decision); }));

  auto t = std::make_shared<Table>();
  t->inline_keys(&S::decision, core::monitor_config_table())
      .custom(key_file())
      .text_or("sender", &S::sender, "ssm_command_t.sender: must equal the bridge's accepted monitor sender")
      .section("inputs", config::whole, inputs, "the authenticated inputs")
      .section("auth", &S::auth, auth, "age window and clock-skew bound of every input")
      .number_or("heartbeat_hz", &S::heartbeat_hz, Range::closed(10.0, 1000.0),
                 "SSM_COMMAND heartbeat (the bridge's watchdog is 100 ms)")
      .number_or("decision_period_s", &S::decision_period_s, Range::closed(0.001, 0.05),
                 "timer decisions between inputs")
      .number_or("health_rate_hz", &S::health_rate_hz, Range::closed(1.0, 10.0), "HEALTH rate")
      .flag_or("publish_status", &S::publish_status, "SSM_STATUS after every decision")
      .section("channels", &S::channels, channels, "channel names", false)
      .finish(apply_auth_window);
  return t;
}

const Table& settings_table() {
  static const std::shared_ptr<const Table> table = make_table();
  return *table;
}

}  // namespace

MonitorSettings read_monitor_settings(const YAML::Node& root, const std::filesystem::path& file) {
  MonitorSettings s;
  s.source = file;
  config::Errors errors;
  const config::Reader top(root, "", errors);
  top.reject_unknown({"ssm_monitor"});
  if (const config::Reader r = top.child("ssm_monitor"); r.valid()) {
    settings_table().read(r, s);
    // What the decision will check on every call, here by key before anything runs.
    const config::KeyPath at{nullptr, "ssm_monitor"};
    if (errors.empty()) core::monitor_config_table()->check(s.decision, errors, &at);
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

std::string monitor_settings_schema() { return settings_table().markdown(); }

}  // namespace ssm::monitor
