#include "ssm/core/safety/monitor_config.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include "ssm/core/base/config_table.hpp"
#include "ssm/core/safety/occlusion_policy.hpp"

namespace ssm::core::inline safety {

namespace {

using config::Range;
using config::Reader;
template <class T>
using Table = config::Table<T>;

constexpr EnumNames<ImpactModel, 2> kImpactModelNames{
    {{{ImpactModel::kMassSpring, "mass_spring"}, {ImpactModel::kHicDuration, "hic"}}}};

Polygon read_polygon(const Reader& r, const std::string& key) {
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

std::optional<MassMatrix3> read_matrix3(const Reader& r, const std::string& key) {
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

std::string body_regions(std::string_view sep, std::string_view quote) {
  std::string out;
  for (const auto& b : body_region_limits()) out += (out.empty() ? "" : std::string(sep)) + std::string(quote) + b.region + std::string(quote);
  return out;
}

std::shared_ptr<const Table<DangerIndexConfig>> danger_table() {
  auto weights = std::make_shared<Table<DangerParams>>();
  weights->number("distance", &DangerParams::weight_distance, Range::non_negative(), "a_d, weight of Di_d")
      .number("force", &DangerParams::weight_force, Range::non_negative(), "a_f, weight of Di_f")
      .number("accel", &DangerParams::weight_accel, Range::non_negative(), "a_a, weight of Di_a");

  const Range hic_range = Range::positive();
  auto t = std::make_shared<Table<DangerIndexConfig>>();
  t->flag("enabled", &DangerIndexConfig::enabled, "danger indices per pair in SSM_STATUS")
      .off_switch("enabled", &DangerIndexConfig::enabled)
      .flag("use_as_slow_cap", &DangerIndexConfig::use_as_slow_cap, "the largest DI-safe speed caps the command")
      .section("weights", &DangerIndexConfig::params, weights, "weights of DI = a_d Di_d + a_f Di_f + a_a Di_a")
      .number("stop_time_s", [](auto& d) -> auto& { return d.params.stop_time_s; }, Range::positive(),
              "T_i of the distance index")
      .number("critical_force_n", [](auto& d) -> auto& { return d.params.critical_force_n; }, Range::positive(),
              "F_c")
      .custom({"body_region", "one of " + body_regions(", ", "`"), "", "", "F_c of the body region",
               [](const Reader& r, DangerIndexConfig& d) {
                 const std::string region = r.text("body_region");
                 if (const BodyRegionLimit* lim = find_body_region(region)) d.params.critical_force_n = lim->force_n;
                 else r.problem("body_region", "unknown region '" + region + "' (" + body_regions(", ", "") + ")");
               }})
      .exactly_one_of("critical_force_n", "body_region")
      // Before hic_limit: the critical acceleration derives from both.
      .number("hic_duration_s", [](auto& d) -> auto& { return d.params.impact.duration_s; }, Range::positive(),
              "dt of the HIC limit and of the `hic` impact model")
      .custom({"hic_limit", "number", "required", hic_range.doc(), "HIC_c: a_c = g (HIC_c / dt)^(1/2.5)",
               [hic_range](const Reader& r, DangerIndexConfig& d) {
                 const double hic = r.number("hic_limit");
                 if (std::string why = hic_range.problem(hic); std::isfinite(hic) && !why.empty())
                   r.problem("hic_limit", std::move(why));
                 if (hic > 0 && d.params.impact.duration_s > 0)
                   d.params.critical_accel_m_s2 = critical_accel_from_hic(hic, d.params.impact.duration_s);
               }})
      .invariant("hic_limit",
                 [](const DangerIndexConfig& d) -> std::string {
                   return d.params.critical_accel_m_s2 > 0.0 ? "" : "the critical acceleration a_c must be > 0";
                 })
      .choice("impact_model", [](auto& d) -> auto& { return d.params.model; }, kImpactModelNames,
              "force and acceleration model of the impact")
      .number("human_mass_kg", [](auto& d) -> auto& { return d.params.impact.human_mass_kg; }, Range::positive(),
              "m, body-part mass")
      .number("stiffness_n_m", [](auto& d) -> auto& { return d.params.impact.stiffness_n_m; }, Range::positive(),
              "K, stiffness of the contact")
      .number("robot_mass_kg", [](auto& d) -> auto& { return d.params.impact.robot_mass_kg; }, Range::positive(),
              "M, effective robot mass")
      .custom({"mass_matrix_kg", "3x3 list of lists", "", "",
               "M_v in the robot frame: the effective mass along each pair's direction",
               [](const Reader& r, DangerIndexConfig& d) { d.mass_matrix_kg = read_matrix3(r, "mass_matrix_kg"); },
               [](const DangerIndexConfig& d) -> std::string {
                 return !d.mass_matrix_kg || principal_masses(*d.mass_matrix_kg) ? ""
                                                                                  : "must be symmetric positive definite";
               },
               [](const DangerIndexConfig& d) { return d.mass_matrix_kg.has_value(); }})
      .exactly_one_of("robot_mass_kg", "mass_matrix_kg");
  return t;
}

std::shared_ptr<const Table<MonitorConfig>> make_monitor_table() {
  using C = MonitorConfig;
  auto timeouts = std::make_shared<Table<C>>();
  timeouts->number("tracks_s", &C::tracks_timeout_s, Range::positive(), "TRACKS stale after this age")
      .number("robot_s", &C::robot_timeout_s, Range::positive(), "ROBOT_CIRCLES stale after this age")
      .number("occlusion_s", &C::occlusion_timeout_s, Range::positive(), "OCCLUSION stale after this age");
  auto slow = std::make_shared<Table<C>>();
  slow->flag("enabled", &C::slow_enabled, "try the caps before a stop")
      .numbers("caps_m_s", &C::slow_caps_m_s, Range::positive(),
               "caps tried from the top, below the programmed speed; empty: the closed-form largest speed")
      .number("min_cap_m_s", &C::slow_min_cap_m_s, Range::positive(), "no cap below this")
      .finish([](C& c) { std::sort(c.slow_caps_m_s.begin(), c.slow_caps_m_s.end(), std::greater<>()); });
  auto degraded = std::make_shared<Table<C>>();
  degraded->number("extra_margin_m", &C::degraded_extra_margin_m, Range::non_negative(), "added to C")
      .number("max_speed_m_s", &C::degraded_max_speed_m_s, Range::non_negative(), "speed limit after the first stop");
  auto occlusion = std::make_shared<Table<C>>();
  occlusion->choice("policy", &C::occlusion_policy, kOcclusionPolicyNames, "what a hidden region does")
      .number("min_area_m2", &C::occlusion_min_area_m2, Range::non_negative(), "smaller hidden parts are ignored");

  auto t = std::make_shared<Table<C>>();
  t->choice("mode", &C::mode, kSeparationModeNames, "K_H, K_R and C by mode (Decision 2.); `--mode` overrides")
      .number("t_r_s", &C::t_r_s, Range::non_negative(), "T_R, reaction time (detection plus command)")
      .number("a_m_s2", &C::a_m_s2, Range::positive(), "A, worst-case deceleration")
      .number("c_h_m", &C::c_h_m, Range::non_negative(), "C_H (at least the track radius is used)")
      .number("c_r_m", &C::c_r_m, Range::non_negative(), "C_R (at least the circle radius is used)")
      .number("k_h_static_m_s", &C::k_h_static_m_s, Range::positive(),
              "static K_H and K_H of unseen people (2.0, ISO 13855)")
      .number("human_speed_floor_m_s", &C::human_speed_floor_m_s, Range::non_negative(),
              "K_H never below this in dynamic/directional")
      .number("k_sigma", &C::k_sigma, Range::non_negative(), "multiplier of the standard deviations from the covariance")
      .number("hysteresis_m", &C::hysteresis_m, Range::non_negative(), "release only when D - S >= this")
      .number("hold_time_s", &C::hold_time_s, Range::non_negative(), "... continuously for this long")
      .number("max_future_skew_s", &C::max_future_skew_s, Range::non_negative(),
              "inputs stamped further in the future are contradictory")
      .section("timeouts", config::whole, timeouts, "input ages (s) at which each input is stale")
      .section("slow", config::whole, slow, "slow band (Decision 4.)")
      .section("degraded", config::whole, degraded, "while the tracker is DEGRADED (Decision 6.)")
      .section("occlusion", config::whole, occlusion, "hidden regions (Decision 5.)")
      .custom({"protected_area", "list of [x, y]", "optional", "",
               "convex polygon: only the part of a hidden region inside it counts (none: all of it)",
               [](const Reader& r, C& c) {
                 if (r.has("protected_area")) c.protected_area = read_polygon(r, "protected_area");
               },
               [](const C& c) -> std::string {
                 if (c.protected_area.empty()) return "";
                 if (c.protected_area.size() < 3) return "must be a list of at least 3 [x, y] vertices";
                 return is_convex(c.protected_area) ? "" : "must be convex (occluded regions are clipped to it)";
               }})
      .section("danger_index", &C::danger, danger_table(), "danger index (Decision 7.)");
  return t;
}

}  // namespace

const std::shared_ptr<const config::Table<MonitorConfig>>& monitor_config_table() {
  static const std::shared_ptr<const config::Table<MonitorConfig>> table = make_monitor_table();
  return table;
}

std::string validate(const MonitorConfig& c) {
  config::Errors errors;
  monitor_config_table()->check(c, errors);
  std::string why;
  for (const auto& p : errors.problems()) why += (why.empty() ? "" : "; ") + p.key + ": " + p.what;
  return why;
}

}  // namespace ssm::core::safety
