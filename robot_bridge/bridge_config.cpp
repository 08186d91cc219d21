#include "robot_bridge/bridge_config.hpp"

#include <cmath>

namespace ssm::robot_bridge {

namespace {

core::DurationUs seconds(const config::Reader& r, std::string_view key, double fallback_s, double lo_s,
                         double hi_s) {
  const double v = r.number_or(key, fallback_s);
  r.require_range(key, v, lo_s, hi_s);
  return std::isfinite(v) ? core::s_to_us(v) : 0;
}

void load_model(const config::Reader& r, const std::filesystem::path& model_file, BridgeConfig& cfg) {
  cfg.robot_model_file = model_file;
  try {
    cfg.model = core::load_robot_model(model_file);
  } catch (const config::ConfigError& e) {
    for (const auto& p : e.errors().problems())
      r.problem(r.has("cell") ? "cell" : "robot_model",
                "robot model '" + model_file.string() + "': " + (p.key.empty() ? "" : p.key + ": ") + p.what);
  }
}

// The checks that depend on the backend (and on a model a --cell may replace).
void check_backend(const BridgeConfig& cfg, config::Errors& errors) {
  if (cfg.backend != Backend::kUrRtde) return;
  if (cfg.model.dof() != 6)
    errors.add("backend", "ur-rtde needs a 6-joint robot model, '" + cfg.model.name + "' has " +
                              std::to_string(cfg.model.dof()));
  for (const auto& j : cfg.model.joints)
    if (j.type != core::JointType::kRevolute) {
      errors.add("backend", "ur-rtde needs revolute joints only, '" + j.name + "' is prismatic");
      break;
    }
}

}  // namespace

const char* to_string(Backend b) { return b == Backend::kUrRtde ? "ur-rtde" : "line"; }
std::optional<Backend> parse_backend(std::string_view s) {
  if (s == "line") return Backend::kLine;
  if (s == "ur-rtde") return Backend::kUrRtde;
  return std::nullopt;
}

void override_backend(BridgeConfig& cfg, Backend b) {
  config::Errors errors;
  if (b == Backend::kUrRtde && cfg.ur.dashboard_port == 0)
    errors.add("--backend", "ur-rtde needs the config's ur: section (dashboard_port, frequency_hz, programmed_speed_m_s)");
  cfg.backend = b;
  check_backend(cfg, errors);
  if (!errors.empty()) throw config::ConfigError(cfg.source.string(), std::move(errors));
}

std::optional<std::filesystem::path> robot_model_of_cell(const std::filesystem::path& cell_file, std::string& error) {
  config::Errors errors;
  const auto root = config::load_yaml_file(cell_file, errors);
  if (!root) {
    error = "cannot load cell file '" + cell_file.string() + "'" +
            (errors.empty() ? "" : ": " + errors.problems().front().what);
    return std::nullopt;
  }
  const YAML::Node robot = (*root)["robot"];
  const YAML::Node model = robot && robot.IsMap() ? robot["model"] : YAML::Node();
  if (!model || !model.IsScalar() || model.as<std::string>().empty()) {
    error = "cell file '" + cell_file.string() + "' has no robot.model";
    return std::nullopt;
  }
  return config::resolve_path(cell_file, model.as<std::string>());
}

void override_robot_model(BridgeConfig& cfg, const std::filesystem::path& cell_file) {
  config::Errors errors;
  std::string error;
  const auto model_file = robot_model_of_cell(cell_file, error);
  if (!model_file) {
    errors.add("--cell", error);
    throw config::ConfigError(cell_file.string(), std::move(errors));
  }
  try {
    cfg.model = core::load_robot_model(*model_file);
  } catch (const config::ConfigError& e) {
    for (const auto& p : e.errors().problems())
      errors.add("--cell", "robot model '" + model_file->string() + "': " + (p.key.empty() ? "" : p.key + ": ") + p.what);
    throw config::ConfigError(cell_file.string(), std::move(errors));
  }
  check_backend(cfg, errors);
  if (!errors.empty()) throw config::ConfigError(cell_file.string(), std::move(errors));
  const bool default_instance = cfg.instance == cfg.default_instance;
  cfg.robot_model_file = *model_file;
  cfg.default_instance = cfg.model.name.empty() ? "robot" : cfg.model.name;
  if (default_instance) cfg.instance = cfg.default_instance;
}

BridgeConfig read_bridge_config(const YAML::Node& root, const std::filesystem::path& file,
                                config::Errors& errors) {
  BridgeConfig cfg;
  cfg.source = file;
  const config::Reader top(root, "", errors);
  top.reject_unknown({"robot_bridge"});
  const config::Reader r = top.child("robot_bridge");
  if (!r.valid()) return cfg;
  r.reject_unknown({"controller", "robot_model", "cell", "signing", "command_input", "channels",
                    "heartbeat_period_s", "command_timeout_s", "auth", "restriction_hold_s",
                    "velocity_filter", "ack_timeout_s", "controller_timeout_s", "reconnect",
                    "health_rate_hz", "instance", "backend", "ur"});

  if (r.has("backend")) {
    const std::string b = r.text("backend");
    if (const auto parsed = parse_backend(b)) cfg.backend = *parsed;
    else r.problem("backend", "'" + b + "' is neither line nor ur-rtde");
  }
  // ur: is read whenever given (--backend may pick it later), required for ur-rtde.
  if (r.has("ur")) {
    const config::Reader u = r.child("ur");
    u.reject_unknown({"dashboard_port", "frequency_hz", "programmed_speed_m_s", "min_slider_fraction",
                      "slider_refresh_hz", "data_timeout_s", "dashboard_timeout_s", "stop_reaction_s",
                      "model_tolerance"});
    const long long port = u.integer("dashboard_port");
    if (u.has("dashboard_port")) u.require_range("dashboard_port", static_cast<double>(port), 1, 65535);
    cfg.ur.dashboard_port = static_cast<int>(port);
    cfg.ur.frequency_hz = u.number("frequency_hz");
    if (u.has("frequency_hz")) u.require_range("frequency_hz", cfg.ur.frequency_hz, 1.0, 500.0);
    cfg.ur.programmed_speed_m_s = u.number("programmed_speed_m_s");
    if (u.has("programmed_speed_m_s")) u.require_range("programmed_speed_m_s", cfg.ur.programmed_speed_m_s, 0.001, 5.0);
    cfg.ur.min_slider_fraction = u.number_or("min_slider_fraction", 0.01);
    u.require_range("min_slider_fraction", cfg.ur.min_slider_fraction, 0.001, 0.5);
    cfg.ur.slider_refresh_hz = u.number_or("slider_refresh_hz", 25.0);
    u.require_range("slider_refresh_hz", cfg.ur.slider_refresh_hz, 0.0, 500.0);
    cfg.ur.data_timeout_us = seconds(u, "data_timeout_s", 0.1, 0.005, 10.0);
    cfg.ur.dashboard_timeout_us = seconds(u, "dashboard_timeout_s", 1.0, 0.01, 60.0);
    cfg.ur.stop_reaction_us = seconds(u, "stop_reaction_s", 0.5, 0.01, 10.0);
    if (u.has("model_tolerance")) {
      const config::Reader t = u.child("model_tolerance");
      t.reject_unknown({"position_m", "speed_m_s"});
      cfg.ur.model_position_tolerance_m = t.number_or("position_m", 0.01);
      t.require_range("position_m", cfg.ur.model_position_tolerance_m, 1e-6, 1.0);
      cfg.ur.model_speed_tolerance_m_s = t.number_or("speed_m_s", 0.05);
      t.require_range("speed_m_s", cfg.ur.model_speed_tolerance_m_s, 1e-6, 5.0);
    }
  } else if (cfg.backend == Backend::kUrRtde) {
    r.problem("ur", "required for backend ur-rtde (dashboard_port, frequency_hz, programmed_speed_m_s)");
  }

  if (const config::Reader c = r.child("controller"); c.valid()) {
    c.reject_unknown({"host", "port"});
    cfg.controller_host = c.text("host");
    if (c.has("host") && cfg.controller_host.empty()) c.problem("host", "must not be empty");
    const long long port = c.integer("port");
    if (c.has("port")) c.require_range("port", static_cast<double>(port), 1, 65535);
    cfg.controller_port = static_cast<int>(port);
  }

  // The robot model: directly, or through a cell file's robot.model.
  if (r.has("robot_model") == r.has("cell")) {
    r.problem("robot_model", "give exactly one of robot_model (a robot model file) or cell (a cell file)");
  } else if (r.has("robot_model")) {
    load_model(r, config::resolve_path(file, r.text("robot_model")), cfg);
  } else {
    const auto cell_file = config::resolve_path(file, r.text("cell"));
    std::string error;
    if (const auto model_file = robot_model_of_cell(cell_file, error)) load_model(r, *model_file, cfg);
    else r.problem("cell", error);
  }

  // Both required: an unsigned ROBOT_STATE would be rejected by the monitor,
  // and without the monitor's key no command could ever move the robot.
  cfg.signing = common::read_signing(r.child("signing"), file);
  cfg.command_input = common::read_input_auth(r.child("command_input"), file);

  if (r.has("channels")) {
    const config::Reader ch = r.child("channels");
    ch.reject_unknown({"command", "state", "circles", "health"});
    cfg.channels.command = ch.text_or("command", cfg.channels.command);
    cfg.channels.state = ch.text_or("state", cfg.channels.state);
    cfg.channels.circles = ch.text_or("circles", cfg.channels.circles);
    cfg.channels.health = ch.text_or("health", cfg.channels.health);
    for (const char* k : {"command", "state", "circles", "health"})
      if (ch.has(k) && ch.text(k).empty()) ch.problem(k, "must not be empty");
  }

  // The controller's watchdog (default 0.2 s) wants >= 4 heartbeats in it.
  cfg.heartbeat_period_us = seconds(r, "heartbeat_period_s", 0.05, 0.001, 0.2);
  cfg.command_timeout_us = seconds(r, "command_timeout_s", 0.1, 0.001, 5.0);
  cfg.command_input.max_age_us = 500'000;
  cfg.command_input.max_future_us = 200'000;
  if (r.has("auth")) {
    const config::Reader a = r.child("auth");
    a.reject_unknown({"max_age_s", "max_skew_s"});
    cfg.command_input.max_age_us = seconds(a, "max_age_s", 0.5, 0.001, 60.0);
    cfg.command_input.max_future_us = seconds(a, "max_skew_s", 0.2, 0.0, 60.0);
  }
  // A monitor clock further ahead than the window tolerates is reported as a fault in HEALTH.
  cfg.command_input.max_clock_skew_us = cfg.command_input.max_future_us;
  cfg.restriction_hold_us = seconds(r, "restriction_hold_s", 1.0, 0.0, 3600.0);
  if (r.has("velocity_filter")) {
    const config::Reader v = r.child("velocity_filter");
    v.reject_unknown({"tau_s", "max_gap_s"});
    cfg.velocity.tau_s = v.number_or("tau_s", 0.02);
    v.require_range("tau_s", cfg.velocity.tau_s, 0.0, 10.0);
    cfg.velocity.max_gap_s = v.number_or("max_gap_s", 0.5);
    v.require_range("max_gap_s", cfg.velocity.max_gap_s, 0.001, 60.0);
  }
  cfg.ack_timeout_us = seconds(r, "ack_timeout_s", 0.1, 0.001, 10.0);
  cfg.controller_timeout_us = seconds(r, "controller_timeout_s", 0.5, 0.01, 60.0);
  if (r.has("reconnect")) {
    const config::Reader rc = r.child("reconnect");
    rc.reject_unknown({"min_s", "max_s"});
    cfg.reconnect_min_us = seconds(rc, "min_s", 0.1, 0.001, 60.0);
    cfg.reconnect_max_us = seconds(rc, "max_s", 2.0, 0.001, 600.0);
    if (cfg.reconnect_max_us < cfg.reconnect_min_us) rc.problem("max_s", "must be >= min_s");
  }
  cfg.health_rate_hz = r.number_or("health_rate_hz", 2.0);
  r.require_range("health_rate_hz", cfg.health_rate_hz, 1.0, 10.0);
  cfg.default_instance = cfg.model.name.empty() ? "robot" : cfg.model.name;
  cfg.instance = r.text_or("instance", cfg.default_instance);
  if (errors.empty()) check_backend(cfg, errors);
  return cfg;
}

BridgeConfig load_bridge_config(const std::filesystem::path& file) {
  config::Errors errors;
  BridgeConfig cfg;
  if (const auto root = config::load_yaml_file(file, errors)) cfg = read_bridge_config(*root, file, errors);
  if (!errors.empty()) throw config::ConfigError(file.string(), std::move(errors));
  return cfg;
}

core::ControllerSessionConfig session_config(const BridgeConfig& cfg) {
  core::ControllerSessionConfig s;
  s.controller = cfg.controller_host + ":" + std::to_string(cfg.controller_port);
  s.monitor_sender = cfg.monitor_sender();
  s.robot_name = cfg.model.name;
  s.njoints = cfg.model.dof();
  s.heartbeat_period_us = cfg.heartbeat_period_us;
  s.ack_timeout_us = cfg.ack_timeout_us;
  s.controller_timeout_us = cfg.controller_timeout_us;
  s.reconnect_min_us = cfg.reconnect_min_us;
  s.reconnect_max_us = cfg.reconnect_max_us;
  return s;
}

core::UrSessionConfig ur_session_config(const BridgeConfig& cfg) {
  core::UrSessionConfig s;
  s.rtde_endpoint = cfg.controller_host + ":" + std::to_string(cfg.controller_port);
  s.dashboard_endpoint = cfg.controller_host + ":" + std::to_string(cfg.ur.dashboard_port);
  s.model = cfg.model;
  s.frequency_hz = cfg.ur.frequency_hz;
  s.programmed_speed_m_s = cfg.ur.programmed_speed_m_s;
  s.min_slider_fraction = cfg.ur.min_slider_fraction;
  s.slider_refresh_us = cfg.ur.slider_refresh_hz > 0.0 ? core::s_to_us(1.0 / cfg.ur.slider_refresh_hz) : 0;
  s.data_timeout_us = cfg.ur.data_timeout_us;
  s.connect_timeout_us = cfg.controller_timeout_us;
  s.dashboard_timeout_us = cfg.ur.dashboard_timeout_us;
  s.stop_reaction_us = cfg.ur.stop_reaction_us;
  s.model_position_tolerance_m = cfg.ur.model_position_tolerance_m;
  s.model_speed_tolerance_m_s = cfg.ur.model_speed_tolerance_m_s;
  s.reconnect_min_us = cfg.reconnect_min_us;
  s.reconnect_max_us = cfg.reconnect_max_us;
  return s;
}

}  // namespace ssm::robot_bridge
