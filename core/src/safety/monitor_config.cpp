#include "ssm/core/safety/monitor_config.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>

#include "ssm/core/safety/occlusion_policy.hpp"

namespace ssm::core::inline safety {

const char* to_string(SeparationMode m) {
  switch (m) {
    case SeparationMode::kStatic: return "static";
    case SeparationMode::kDynamic: return "dynamic";
    case SeparationMode::kDirectional: return "directional";
  }
  return "?";
}

std::optional<SeparationMode> parse_mode(const std::string& s) {
  if (s == "static") return SeparationMode::kStatic;
  if (s == "dynamic") return SeparationMode::kDynamic;
  if (s == "directional") return SeparationMode::kDirectional;
  return std::nullopt;
}

const char* to_string(OcclusionPolicy p) {
  switch (p) {
    case OcclusionPolicy::kIgnore: return "ignore";
    case OcclusionPolicy::kSlow: return "slow";
    case OcclusionPolicy::kStop: return "stop";
  }
  return "?";
}

const std::vector<std::string>& monitor_config_keys() {
  static const std::vector<std::string> keys = {
      "mode", "t_r_s", "a_m_s2", "c_h_m", "c_r_m", "k_h_static_m_s", "human_speed_floor_m_s",
      "k_sigma", "hysteresis_m", "hold_time_s", "max_future_skew_s", "timeouts", "slow",
      "degraded", "occlusion", "protected_area", "danger_index"};
  return keys;
}

namespace {

Polygon read_polygon(const config::Reader& r, const std::string& key) {
  Polygon poly;
  const YAML::Node pa = r.node()[key];
  if (!pa.IsSequence() || pa.size() < 3) {
    r.problem(key, "must be a list of at least 3 [x, y] vertices");
    return poly;
  }
  for (std::size_t i = 0; i < pa.size(); ++i) {
    const YAML::Node v = pa[i];
    try {
      if (!v.IsSequence() || v.size() != 2) throw YAML::Exception(YAML::Mark(), "");
      poly.push_back({v[0].as<double>(), v[1].as<double>()});
    } catch (const YAML::Exception&) {
      r.problem(key + "[" + std::to_string(i) + "]", "must be [x, y]");
    }
  }
  return poly;
}

std::optional<MassMatrix3> read_matrix3(const config::Reader& r, const std::string& key) {
  const YAML::Node n = r.node()[key];
  MassMatrix3 m;
  try {
    if (!n.IsSequence() || n.size() != 3) throw YAML::Exception(YAML::Mark(), "");
    for (int i = 0; i < 3; ++i) {
      if (!n[i].IsSequence() || n[i].size() != 3) throw YAML::Exception(YAML::Mark(), "");
      for (int j = 0; j < 3; ++j) m(i, j) = n[i][j].as<double>();
    }
  } catch (const YAML::Exception&) {
    r.problem(key, "must be a 3x3 list of lists of numbers (kg)");
    return std::nullopt;
  }
  return m;
}

DangerIndexConfig read_danger(const config::Reader& d) {
  DangerIndexConfig c;
  d.reject_unknown({"enabled", "use_as_slow_cap", "weights", "stop_time_s", "critical_force_n",
                    "body_region", "hic_limit", "hic_duration_s", "impact_model", "human_mass_kg",
                    "stiffness_n_m", "robot_mass_kg", "mass_matrix_kg"});
  c.enabled = d.flag("enabled");
  if (!c.enabled && d.node().size() == 1) return c;  // `{enabled: false}` needs nothing else
  c.use_as_slow_cap = d.flag("use_as_slow_cap");
  const auto w = d.child("weights");
  if (w.valid()) {
    w.reject_unknown({"distance", "force", "accel"});
    c.params.weight_distance = w.number("distance");
    c.params.weight_force = w.number("force");
    c.params.weight_accel = w.number("accel");
    w.require_non_negative("distance", c.params.weight_distance);
    w.require_non_negative("force", c.params.weight_force);
    w.require_non_negative("accel", c.params.weight_accel);
  }
  c.params.stop_time_s = d.number("stop_time_s");
  d.require_positive("stop_time_s", c.params.stop_time_s);
  if (d.has("body_region") == d.has("critical_force_n")) {
    d.problem("critical_force_n", "give exactly one of critical_force_n or body_region");
  } else if (d.has("body_region")) {
    const std::string region = d.text("body_region");
    const BodyRegionLimit* lim = find_body_region(region);
    if (lim) c.params.critical_force_n = lim->force_n;
    else d.problem("body_region", "unknown region '" + region + "' (head, hand, arm, back, maxilla, standard)");
  } else {
    c.params.critical_force_n = d.number("critical_force_n");
    d.require_positive("critical_force_n", c.params.critical_force_n);
  }
  const double hic = d.number("hic_limit");
  c.params.impact.duration_s = d.number("hic_duration_s");
  d.require_positive("hic_limit", hic);
  d.require_positive("hic_duration_s", c.params.impact.duration_s);
  if (hic > 0 && c.params.impact.duration_s > 0)
    c.params.critical_accel_m_s2 = critical_accel_from_hic(hic, c.params.impact.duration_s);
  const std::string model = d.text("impact_model");
  d.require_one_of("impact_model", model, {"mass_spring", "hic"});
  c.params.model = model == "hic" ? ImpactModel::kHicDuration : ImpactModel::kMassSpring;
  c.params.impact.human_mass_kg = d.number("human_mass_kg");
  c.params.impact.stiffness_n_m = d.number("stiffness_n_m");
  d.require_positive("human_mass_kg", c.params.impact.human_mass_kg);
  d.require_positive("stiffness_n_m", c.params.impact.stiffness_n_m);
  if (d.has("mass_matrix_kg") == d.has("robot_mass_kg")) {
    d.problem("robot_mass_kg", "give exactly one of robot_mass_kg or mass_matrix_kg");
  } else if (d.has("robot_mass_kg")) {
    c.params.impact.robot_mass_kg = d.number("robot_mass_kg");
    d.require_positive("robot_mass_kg", c.params.impact.robot_mass_kg);
  } else {
    c.mass_matrix_kg = read_matrix3(d, "mass_matrix_kg");
    if (c.mass_matrix_kg && !principal_masses(*c.mass_matrix_kg))
      d.problem("mass_matrix_kg", "must be symmetric positive definite");
  }
  return c;
}

}  // namespace

MonitorConfig read_monitor_config(const config::Reader& r) {
  MonitorConfig c;
  const std::string mode = r.text("mode");
  if (auto m = parse_mode(mode)) c.mode = *m;
  else if (r.has("mode")) r.require_one_of("mode", mode, {"static", "dynamic", "directional"});
  const auto positive = [&](const config::Reader& rr, const char* key, double& out) {
    out = rr.number(key);
    rr.require_positive(key, out);
  };
  const auto non_negative = [&](const config::Reader& rr, const char* key, double& out) {
    out = rr.number(key);
    rr.require_non_negative(key, out);
  };
  non_negative(r, "t_r_s", c.t_r_s);
  positive(r, "a_m_s2", c.a_m_s2);
  non_negative(r, "c_h_m", c.c_h_m);
  non_negative(r, "c_r_m", c.c_r_m);
  positive(r, "k_h_static_m_s", c.k_h_static_m_s);
  non_negative(r, "human_speed_floor_m_s", c.human_speed_floor_m_s);
  non_negative(r, "k_sigma", c.k_sigma);
  non_negative(r, "hysteresis_m", c.hysteresis_m);
  non_negative(r, "hold_time_s", c.hold_time_s);
  non_negative(r, "max_future_skew_s", c.max_future_skew_s);
  if (const auto t = r.child("timeouts"); t.valid()) {
    t.reject_unknown({"tracks_s", "robot_s", "occlusion_s"});
    positive(t, "tracks_s", c.tracks_timeout_s);
    positive(t, "robot_s", c.robot_timeout_s);
    positive(t, "occlusion_s", c.occlusion_timeout_s);
  }
  if (const auto s = r.child("slow"); s.valid()) {
    s.reject_unknown({"enabled", "caps_m_s", "min_cap_m_s"});
    c.slow_enabled = s.flag("enabled");
    c.slow_caps_m_s = s.numbers("caps_m_s");
    for (std::size_t i = 0; i < c.slow_caps_m_s.size(); ++i)
      s.require_positive("caps_m_s[" + std::to_string(i) + "]", c.slow_caps_m_s[i]);
    std::sort(c.slow_caps_m_s.begin(), c.slow_caps_m_s.end(), std::greater<>());
    positive(s, "min_cap_m_s", c.slow_min_cap_m_s);
  }
  if (const auto d = r.child("degraded"); d.valid()) {
    d.reject_unknown({"extra_margin_m", "max_speed_m_s"});
    non_negative(d, "extra_margin_m", c.degraded_extra_margin_m);
    non_negative(d, "max_speed_m_s", c.degraded_max_speed_m_s);
  }
  if (const auto o = r.child("occlusion"); o.valid()) {
    o.reject_unknown({"policy", "min_area_m2"});
    const std::string p = o.text("policy");
    o.require_one_of("policy", p, {"ignore", "slow", "stop"});
    c.occlusion_policy = p == "ignore" ? OcclusionPolicy::kIgnore
                         : p == "stop" ? OcclusionPolicy::kStop
                                       : OcclusionPolicy::kSlow;
    non_negative(o, "min_area_m2", c.occlusion_min_area_m2);
  }
  if (r.has("protected_area")) {
    c.protected_area = read_polygon(r, "protected_area");
    if (c.protected_area.size() >= 3 && !is_convex(c.protected_area))
      r.problem("protected_area", "must be convex (occluded regions are clipped to it)");
  }
  if (const auto d = r.child("danger_index"); d.valid()) c.danger = read_danger(d);
  return c;
}

std::string validate(const MonitorConfig& c) {
  std::ostringstream why;
  const auto bad = [](double v) { return !std::isfinite(v) || v < 0.0; };
  if (bad(c.t_r_s)) why << "t_r_s must be >= 0; ";
  if (!(c.a_m_s2 > 0.0) || !std::isfinite(c.a_m_s2)) why << "a_m_s2 must be > 0; ";
  if (bad(c.c_h_m) || bad(c.c_r_m)) why << "c_h_m/c_r_m must be >= 0; ";
  if (!(c.k_h_static_m_s > 0.0) || !std::isfinite(c.k_h_static_m_s)) why << "k_h_static_m_s must be > 0; ";
  if (bad(c.human_speed_floor_m_s) || bad(c.k_sigma) || bad(c.hysteresis_m) || bad(c.hold_time_s) ||
      bad(c.max_future_skew_s))
    why << "floor, k_sigma, hysteresis, hold time and skew must be >= 0; ";
  if (!(c.tracks_timeout_s > 0.0) || !(c.robot_timeout_s > 0.0) || !(c.occlusion_timeout_s > 0.0))
    why << "timeouts must be > 0; ";
  if (c.slow_enabled && !(c.slow_min_cap_m_s > 0.0)) why << "slow.min_cap_m_s must be > 0; ";
  for (double cap : c.slow_caps_m_s)
    if (!(cap > 0.0) || !std::isfinite(cap)) why << "slow caps must be > 0; ";
  if (bad(c.degraded_extra_margin_m) || bad(c.degraded_max_speed_m_s)) why << "degraded values must be >= 0; ";
  if (!c.protected_area.empty() && c.protected_area.size() < 3) why << "protected_area needs >= 3 vertices; ";
  if (c.danger.enabled) {
    const auto& p = c.danger.params;
    if (!(p.critical_force_n > 0.0) || !(p.critical_accel_m_s2 > 0.0) || !(p.stop_time_s > 0.0) ||
        !(p.impact.human_mass_kg > 0.0) || !(p.impact.stiffness_n_m > 0.0) ||
        (!c.danger.mass_matrix_kg && !(p.impact.robot_mass_kg > 0.0)))
      why << "danger_index parameters must be > 0; ";
  }
  std::string s = why.str();
  if (s.size() >= 2) s.resize(s.size() - 2);
  return s;
}

}  // namespace ssm::core::safety
