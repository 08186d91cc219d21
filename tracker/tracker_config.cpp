#include "tracker_config.hpp"

#include <fstream>
#include <sstream>

#include "ssm/common/auth_config.hpp"
#include "ssm/core/base/config.hpp"
#include "ssm/core/base/key_file.hpp"

namespace ssm::tracker {

namespace {

// Optional number, checked > 0 (or >= 0) when present.
double positive_or(const config::Reader& r, std::string_view key, double fallback) {
  const double v = r.number_or(key, fallback);
  r.require_positive(key, v);
  return v;
}
double non_negative_or(const config::Reader& r, std::string_view key, double fallback) {
  const double v = r.number_or(key, fallback);
  r.require_non_negative(key, v);
  return v;
}
int positive_int_or(const config::Reader& r, std::string_view key, int fallback) {
  const long long v = r.integer_or(key, fallback);
  if (v <= 0) r.problem(key, "must be > 0, got " + std::to_string(v));
  return static_cast<int>(v);
}

// `scans:` {key_files, senders}; senders are checked against the cell later.
void read_scan_auth(const config::Reader& r, const std::filesystem::path& file, ScanAuth& a) {
  if (!r.valid()) return;
  r.reject_unknown({"key_files", "senders"});
  a.keys = common::read_key_files(r, file);
  const YAML::Node senders = r.node()["senders"];
  if (!senders) {
    r.problem("senders", "missing (scanner id -> sender name, e.g. {left: scanner_left})");
  } else if (!senders.IsMap()) {
    r.problem("senders", "must map scanner ids to sender names, e.g. {left: scanner_left}");
  } else {
    for (const auto& kv : senders) {
      const std::string id = kv.first.as<std::string>();
      const std::string name = kv.second.IsScalar() ? kv.second.as<std::string>() : std::string();
      if (name.empty())
        r.problem("senders." + id, "must be a sender name");
      else
        a.senders[id] = name;
    }
  }
}

// `auth:` {max_age_s, max_future_s, max_clock_skew_s, hold_s}: all required.
void read_auth_windows(const config::Reader& r, ScanAuth& a) {
  if (!r.valid()) return;
  r.reject_unknown({"max_age_s", "max_future_s", "max_clock_skew_s", "hold_s"});
  const auto required_positive = [&](const char* key, double& out) {
    if (!r.has(key)) {
      r.problem(key, "missing");
      return;
    }
    out = r.number(key);
    r.require_positive(key, out);
  };
  required_positive("max_age_s", a.max_age_s);
  required_positive("max_future_s", a.max_future_s);
  required_positive("max_clock_skew_s", a.max_clock_skew_s);
  required_positive("hold_s", a.hold_s);
}

}  // namespace

common::InputAuth TrackerConfig::scan_input_auth(const std::string& scanner_id) const {
  common::InputAuth a;
  const auto it = scan_auth.senders.find(scanner_id);
  a.sender = it != scan_auth.senders.end() ? it->second : std::string();
  a.keys = scan_auth.keys;
  a.max_age_us = core::s_to_us(scan_auth.max_age_s);
  a.max_future_us = core::s_to_us(scan_auth.max_future_s);
  a.max_clock_skew_us = core::s_to_us(scan_auth.max_clock_skew_s);
  return a;
}

namespace {

// pipeline.legs.classifier: a trained model (tools/ssm_train_legs) and its two
// thresholds, all required when the section is there.
void read_leg_classifier(const config::Reader& c, const std::filesystem::path& file, core::LegParams& legs) {
  c.reject_unknown({"model", "min_leg_probability", "shield_leg_probability", "person_sure_frames"});
  for (const char* key : {"model", "min_leg_probability", "shield_leg_probability", "person_sure_frames"})
    if (!c.has(key)) c.problem(key, "missing (every classifier key is required)");
  if (c.has("min_leg_probability")) {
    legs.min_leg_probability = c.number("min_leg_probability");
    c.require_range("min_leg_probability", legs.min_leg_probability, 0.0, 1.0);
  }
  if (c.has("shield_leg_probability")) {
    legs.shield_leg_probability = c.number("shield_leg_probability");
    c.require_range("shield_leg_probability", legs.shield_leg_probability, 0.0, 1.0);
  }
  if (c.has("person_sure_frames")) {
    legs.person_sure_frames = static_cast<int>(c.integer("person_sure_frames"));
    if (legs.person_sure_frames < 1) c.problem("person_sure_frames", "must be >= 1");
  }
  if (!c.has("model")) return;
  try {
    legs.classifier = load_leg_classifier(config::resolve_path(file, c.text("model")));
  } catch (const std::exception& e) {
    c.problem("model", e.what());
  }
}

}  // namespace

std::shared_ptr<const core::LegClassifier> load_leg_classifier(const std::filesystem::path& model) {
  std::ifstream in(model, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + model.string());
  std::ostringstream text;
  text << in.rdbuf();
  try {
    return std::make_shared<const core::LegClassifier>(core::LegClassifier::from_text(text.str()));
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(model.string() + ": " + e.what());
  }
}

core::PipelineParams read_pipeline_params(const config::Reader& r, const std::filesystem::path& file) {
  core::PipelineParams p;
  if (!r.valid()) return p;
  r.reject_unknown({"background_tolerance_m", "occlusion_every_n_frames", "cluster", "legs", "tracks",
                    "visibility", "occlusion"});
  p.background_tolerance_m = positive_or(r, "background_tolerance_m", p.background_tolerance_m);
  p.occlusion_every_n_frames =
      static_cast<int>(r.integer_or("occlusion_every_n_frames", p.occlusion_every_n_frames));
  if (p.occlusion_every_n_frames < 0) r.problem("occlusion_every_n_frames", "must be >= 0 (0 = off)");
  if (r.has("cluster")) {
    const auto c = r.child("cluster");
    c.reject_unknown({"jump_m", "max_gap_beams", "cluster_tolerance_m", "max_points"});
    p.cluster.jump_m = positive_or(c, "jump_m", p.cluster.jump_m);
    p.cluster.max_gap_beams = static_cast<int>(c.integer_or("max_gap_beams", p.cluster.max_gap_beams));
    if (p.cluster.max_gap_beams < 0) c.problem("max_gap_beams", "must be >= 0");
    p.cluster.cluster_tolerance_m = positive_or(c, "cluster_tolerance_m", p.cluster.cluster_tolerance_m);
    p.cluster.max_points = positive_int_or(c, "max_points", p.cluster.max_points);
  }
  if (r.has("legs")) {
    const auto l = r.child("legs");
    l.reject_unknown({"min_points", "min_width_m", "max_width_m", "merge_distance_m",
                      "max_leg_separation_m", "leg_radius_m", "min_radius_m", "min_thickness_ratio",
                      "straight_min_width_m", "classifier"});
    p.legs.min_points = positive_int_or(l, "min_points", p.legs.min_points);
    p.legs.min_width_m = non_negative_or(l, "min_width_m", p.legs.min_width_m);
    p.legs.max_width_m = positive_or(l, "max_width_m", p.legs.max_width_m);
    p.legs.merge_distance_m = non_negative_or(l, "merge_distance_m", p.legs.merge_distance_m);
    p.legs.max_leg_separation_m = positive_or(l, "max_leg_separation_m", p.legs.max_leg_separation_m);
    p.legs.leg_radius_m = positive_or(l, "leg_radius_m", p.legs.leg_radius_m);
    p.legs.min_radius_m = positive_or(l, "min_radius_m", p.legs.min_radius_m);
    p.legs.min_thickness_ratio = non_negative_or(l, "min_thickness_ratio", p.legs.min_thickness_ratio);
    p.legs.straight_min_width_m = non_negative_or(l, "straight_min_width_m", p.legs.straight_min_width_m);
    if (p.legs.min_width_m > p.legs.max_width_m) l.problem("min_width_m", "must be <= max_width_m");
    if (l.has("classifier")) read_leg_classifier(l.child("classifier"), file, p.legs);
  }
  if (r.has("tracks")) {
    const auto t = r.child("tracks");
    t.reject_unknown({"accel_var_m2_s4", "meas_var_m2", "init_vel_var_m2_s2", "one_leg_meas_var_m2",
                      "lone_leg_meas_var_m2", "leg_memory_s", "both_legs_width_m", "leg_spread_m", "leg_gate_m",
                      "gate_sigmas", "gate_distance_m", "step_reach_m", "birth_exclusion_m", "lone_birth_exclusion_m",
                      "confirm_hits", "confirm_s", "coast_after_s", "coast_timeout_s", "hidden_timeout_s",
                      "tentative_timeout_s", "radius_smoothing", "gait"});
    auto& k = p.tracks.kalman;
    auto& tp = p.tracks;
    k.accel_var_m2_s4 = positive_or(t, "accel_var_m2_s4", k.accel_var_m2_s4);
    k.meas_var_m2 = positive_or(t, "meas_var_m2", k.meas_var_m2);
    k.init_vel_var_m2_s2 = positive_or(t, "init_vel_var_m2_s2", k.init_vel_var_m2_s2);
    tp.one_leg_meas_var_m2 = positive_or(t, "one_leg_meas_var_m2", tp.one_leg_meas_var_m2);
    tp.lone_leg_meas_var_m2 = positive_or(t, "lone_leg_meas_var_m2", tp.lone_leg_meas_var_m2);
    tp.leg_memory_s = non_negative_or(t, "leg_memory_s", tp.leg_memory_s);
    tp.both_legs_width_m = positive_or(t, "both_legs_width_m", tp.both_legs_width_m);
    tp.leg_spread_m = positive_or(t, "leg_spread_m", tp.leg_spread_m);
    tp.leg_gate_m = positive_or(t, "leg_gate_m", tp.leg_gate_m);
    tp.gate_sigmas = non_negative_or(t, "gate_sigmas", tp.gate_sigmas);
    tp.gate_distance_m = positive_or(t, "gate_distance_m", tp.gate_distance_m);
    tp.step_reach_m = positive_or(t, "step_reach_m", tp.step_reach_m);
    tp.birth_exclusion_m = non_negative_or(t, "birth_exclusion_m", tp.birth_exclusion_m);
    tp.lone_birth_exclusion_m = non_negative_or(t, "lone_birth_exclusion_m", tp.lone_birth_exclusion_m);
    tp.confirm_hits = positive_int_or(t, "confirm_hits", tp.confirm_hits);
    tp.confirm_s = non_negative_or(t, "confirm_s", tp.confirm_s);
    tp.coast_after_s = positive_or(t, "coast_after_s", tp.coast_after_s);
    tp.coast_timeout_s = positive_or(t, "coast_timeout_s", tp.coast_timeout_s);
    tp.hidden_timeout_s = positive_or(t, "hidden_timeout_s", tp.hidden_timeout_s);
    tp.tentative_timeout_s = positive_or(t, "tentative_timeout_s", tp.tentative_timeout_s);
    tp.radius_smoothing = t.number_or("radius_smoothing", tp.radius_smoothing);
    t.require_range("radius_smoothing", tp.radius_smoothing, 0.0, 1.0);
    if (tp.one_leg_meas_var_m2 < k.meas_var_m2)
      t.problem("one_leg_meas_var_m2", "must be >= meas_var_m2 (one leg tells less than two)");
    if (tp.lone_leg_meas_var_m2 < tp.one_leg_meas_var_m2)
      t.problem("lone_leg_meas_var_m2", "must be >= one_leg_meas_var_m2");
    if (tp.leg_gate_m > tp.gate_distance_m) t.problem("leg_gate_m", "must be <= gate_distance_m");
    if (tp.lone_birth_exclusion_m < tp.birth_exclusion_m)
      t.problem("lone_birth_exclusion_m", "must be >= birth_exclusion_m");
    if (tp.hidden_timeout_s < tp.coast_timeout_s)
      t.problem("hidden_timeout_s", "must be >= coast_timeout_s");
    if (t.has("gait")) {
      // The walker's gait (core/tracking/gait.hpp, tracker/README.md "Person tracks").
      const auto g = t.child("gait");
      g.reject_unknown({"still_m", "min_speed_m_s", "min_swing_s", "gait_still_s", "gait_memory_s", "meas_var_m2",
                        "swing_speed_factor", "landing_ahead_m"});
      auto& gp = tp.gait;
      gp.still_m = positive_or(g, "still_m", gp.still_m);
      gp.min_speed_m_s = positive_or(g, "min_speed_m_s", gp.min_speed_m_s);
      gp.min_swing_s = non_negative_or(g, "min_swing_s", gp.min_swing_s);
      gp.gait_still_s = positive_or(g, "gait_still_s", gp.gait_still_s);
      gp.gait_memory_s = positive_or(g, "gait_memory_s", gp.gait_memory_s);
      gp.meas_var_m2 = positive_or(g, "meas_var_m2", gp.meas_var_m2);
      gp.swing_speed_factor = positive_or(g, "swing_speed_factor", gp.swing_speed_factor);
      gp.landing_ahead_m = non_negative_or(g, "landing_ahead_m", gp.landing_ahead_m);
      if (gp.meas_var_m2 < k.meas_var_m2)
        g.problem("meas_var_m2", "must be >= tracks.meas_var_m2 (a walker's feet tell less than a standing pair)");
    }
  }
  if (r.has("visibility")) {
    const auto v = r.child("visibility");
    v.reject_unknown({"body_radius_m", "occluder_margin_m"});
    p.visibility.body_radius_m = positive_or(v, "body_radius_m", p.visibility.body_radius_m);
    p.visibility.occluder_margin_m = non_negative_or(v, "occluder_margin_m", p.visibility.occluder_margin_m);
  }
  if (r.has("occlusion")) {
    const auto o = r.child("occlusion");
    o.reject_unknown({"same_range_m", "max_merge_span_rad", "min_area_m2"});
    p.occlusion.same_range_m = non_negative_or(o, "same_range_m", p.occlusion.same_range_m);
    p.occlusion.max_merge_span_rad = non_negative_or(o, "max_merge_span_rad", p.occlusion.max_merge_span_rad);
    p.occlusion.min_area_m2 = non_negative_or(o, "min_area_m2", p.occlusion.min_area_m2);
  }
  return p;
}

core::StaticMapParams read_static_map_params(const config::Reader& r) {
  core::StaticMapParams p;
  if (!r.valid()) return p;
  static constexpr const char* kKeys[] = {"cell_size_m",      "extent_m",       "hit_log_odds",  "free_log_odds",
                                          "occupied_log_odds", "min_log_odds",  "max_log_odds",  "decay_per_s",
                                          "free_margin_m",    "max_free_range_m", "track_clearance_m",
                                          "person_travel_m",  "query_radius_m", "birth_max_log_odds", "min_static_s"};
  r.reject_unknown({"cell_size_m", "extent_m", "hit_log_odds", "free_log_odds", "occupied_log_odds", "min_log_odds",
                    "max_log_odds", "decay_per_s", "free_margin_m", "max_free_range_m", "track_clearance_m",
                    "person_travel_m", "query_radius_m", "birth_max_log_odds", "min_static_s"});
  double* out[] = {&p.cell_size_m,   &p.extent_m,         &p.hit_log_odds,      &p.free_log_odds,
                   &p.occupied_log_odds, &p.min_log_odds, &p.max_log_odds,      &p.decay_per_s,
                   &p.free_margin_m, &p.max_free_range_m, &p.track_clearance_m, &p.person_travel_m,
                   &p.query_radius_m, &p.birth_max_log_odds, &p.min_static_s};
  bool complete = true;
  for (std::size_t i = 0; i < std::size(kKeys); ++i) {
    if (!r.has(kKeys[i])) {
      r.problem(kKeys[i], "missing (every static_map key is required)");
      complete = false;
    } else {
      *out[i] = r.number(kKeys[i]);
    }
  }
  if (complete)
    for (const auto& pr : core::static_map_problems(p)) r.problem(pr.key, pr.what);
  return p;
}

core::Background background_for(const TrackerConfig& cfg, const std::filesystem::path& value) {
  if (value == core::kNoBackground) return core::no_background(cfg.cell);
  if (value == core::kOnlineBackground) {
    if (!cfg.static_map_configured) {
      config::Errors errors;
      errors.add("static_map", "missing: `background: online` learns a static map with these parameters");
      throw config::ConfigError("background online", std::move(errors));
    }
    return core::online_background(cfg.cell);
  }
  return load_matching_background(value, cfg.cell);
}

TrackerConfig load_tracker_config(const std::filesystem::path& file,
                                  const std::optional<std::filesystem::path>& cell_file) {
  config::Errors errors;
  TrackerConfig cfg;
  const auto root = config::load_yaml_file(file, errors);
  if (root) {
    config::Reader r(*root, "", errors);
    r.reject_unknown({"cell", "background", "impl", "channels", "assembler", "scan_check",
                      "fault_period_s", "health_rate_hz", "record_timeout_s", "pipeline", "static_map", "scans",
                      "auth", "signing"});
    if (cell_file) {
      // A cell config or a scenario: both carry a `cell:` section (mapping or path).
      config::Errors cell_errors;
      if (const auto cell_root = config::load_yaml_file(*cell_file, cell_errors)) {
        config::Reader top(*cell_root, "", cell_errors);
        cfg.cell = core::read_cell_section(top, *cell_file);
      }
      for (const auto& p : cell_errors.problems())
        errors.add("--cell " + cell_file->string() + ": " + p.key, p.what);
    } else {
      cfg.cell = core::read_cell_section(r, file);
    }
    if (r.has("background")) {
      const std::string bg = r.text("background");  // a file, `none` or `online` (core/tracking/background.hpp)
      cfg.background_file = bg == core::kNoBackground || bg == core::kOnlineBackground
                                ? std::filesystem::path(bg)
                                : config::resolve_path(file, bg);
    }
    cfg.impl = r.text_or("impl", cfg.impl);
    if (r.has("channels")) {
      const auto c = r.child("channels");
      c.reject_unknown({"tracks", "occlusion", "scan_prefix", "health"});
      cfg.channels.tracks = c.text_or("tracks", cfg.channels.tracks);
      cfg.channels.occlusion = c.text_or("occlusion", cfg.channels.occlusion);
      cfg.channels.scan_prefix = c.text_or("scan_prefix", cfg.channels.scan_prefix);
      cfg.channels.health = c.text_or("health", cfg.channels.health);
    }
    if (r.has("assembler")) {
      const auto a = r.child("assembler");
      a.reject_unknown({"max_wait_s", "silent_timeout_s"});
      cfg.assembler.max_wait_s = positive_or(a, "max_wait_s", cfg.assembler.max_wait_s);
      cfg.assembler.silent_timeout_s = positive_or(a, "silent_timeout_s", cfg.assembler.silent_timeout_s);
    }
    if (r.has("scan_check")) {
      const auto s = r.child("scan_check");
      s.reject_unknown({"absurd_factor"});
      cfg.absurd_factor = s.number_or("absurd_factor", cfg.absurd_factor);
      if (cfg.absurd_factor < 1.0) s.problem("absurd_factor", "must be >= 1");
    }
    cfg.fault_period_s = positive_or(r, "fault_period_s", cfg.fault_period_s);
    cfg.health_rate_hz = r.number_or("health_rate_hz", cfg.health_rate_hz);
    r.require_range("health_rate_hz", cfg.health_rate_hz, 1.0, 10.0);
    cfg.record_timeout_s = positive_or(r, "record_timeout_s", cfg.record_timeout_s);
    if (r.has("pipeline")) cfg.pipeline = read_pipeline_params(r.child("pipeline"), file);
    if (r.has("static_map")) {
      cfg.pipeline.static_map = read_static_map_params(r.child("static_map"));
      cfg.static_map_configured = true;
    }
    // Authentication: no defaults (a tracker that accepted anything would be a hole in the cell).
    {
      const auto sr = r.child("scans");
      read_scan_auth(sr, file, cfg.scan_auth);
      if (sr.valid() && sr.has("senders")) {
        for (const auto& s : cfg.cell.scanners)
          if (!cfg.scan_auth.senders.count(s.id))
            sr.problem("senders." + s.id, "missing: every scanner of the cell needs its accepted sender");
        for (const auto& [id, name] : cfg.scan_auth.senders) {
          bool known = false;
          for (const auto& s : cfg.cell.scanners) known = known || s.id == id;
          if (!known) sr.problem("senders." + id, "no scanner '" + id + "' in the cell");
        }
      }
    }
    read_auth_windows(r.child("auth"), cfg.scan_auth);
    cfg.signing = common::read_signing(r.child("signing"), file);
  }
  if (!errors.empty()) throw config::ConfigError(file.string(), std::move(errors));
  return cfg;
}

}  // namespace ssm::tracker

namespace ssm::tracker {
core::Background load_matching_background(const std::filesystem::path& file, const core::CellConfig& cell) {
  core::Background bg = core::load_background(file);
  config::Errors errors;
  for (const auto& m : core::background_mismatches(bg, cell))
    errors.add("background", m + " (recorded with another scanner geometry: record a new one)");
  if (!errors.empty()) throw config::ConfigError(file.string(), std::move(errors));
  return bg;
}
}  // namespace ssm::tracker
