#include <Eigen/Core>

#include <cmath>
#include <cstdio>
#include <ostream>
#include <sstream>

#include "ssm/common/json_writer.hpp"
#include "ssm/core/safety/danger_index.hpp"
#include "ssm/core/safety/impact_model.hpp"
#include "tools/ssm_calc/calc.hpp"

namespace ssm::calc {

void add_danger(CLI::App& sub, DangerArgs& a) {
  sub.add_option("--mass-matrix", a.mass_matrix_kg,
                 "operational-space mass matrix M_v, 9 values row-major (kg), e.g. the PUMA 560:\n"
                 "7.7,-0.2,-1.8,-0.2,30,-0.3,-1.8,-0.3,39")
      ->delimiter(',')->expected(9);
  sub.add_option("--robot-mass", a.robot_mass_kg, "effective robot mass M (kg), instead of --mass-matrix")
      ->check(CLI::PositiveNumber);
  sub.add_option("--direction", a.direction, "impact direction u for m_u = 1/(u^T M_v^-1 u) (default 1,0,0)")
      ->delimiter(',')->expected(3);
  sub.add_option("--human-mass", a.human_mass_kg, "body-part mass m (kg, default 5)")->check(CLI::PositiveNumber);
  sub.add_option("--stiffness", a.stiffness_n_m, "interface stiffness K (N/m, default 250000)")
      ->check(CLI::PositiveNumber);
  sub.add_option("--speed", a.speed_m_s, "robot speed v_r for the indices (m/s, default 0.25)")
      ->check(CLI::NonNegativeNumber);
  sub.add_option("--distance", a.distance_m, "current distance L_i (m, default 1.0)")->check(CLI::PositiveNumber);
  sub.add_option("--stop-time", a.stop_time_s, "stop time T_i of the distance index (s, default 0.51)")
      ->check(CLI::PositiveNumber);
  sub.add_option("--critical-force", a.critical_force_n, "critical force F_c (N, default 130)")
      ->check(CLI::PositiveNumber);
  sub.add_option("--body-region", a.body_region, "F_c from the table: head hand arm back maxilla standard");
  sub.add_option("--hic", a.hic_limit, "HIC limit for a_c = g (HIC/dt)^(1/2.5) (default 250)")
      ->check(CLI::PositiveNumber);
  sub.add_option("--hic-duration", a.hic_duration_s, "impact duration dt (s, default 0.025)")
      ->check(CLI::PositiveNumber);
  sub.add_option("--model", a.model, "impact model: mass_spring (default) or hic")
      ->check(CLI::IsMember({"mass_spring", "hic"}));
  sub.add_option("--weights", a.weights, "a_d,a_f,a_a of DI (default 1,1,1)")->delimiter(',')->expected(3);
  sub.add_option("--forces", a.forces_n, "critical forces (N) of the admissible-mass table (default: body regions)")
      ->delimiter(',');
  sub.add_option("--speeds", a.speeds_m_s, "speeds (m/s) of the admissible-mass table")->delimiter(',');
  sub.add_flag("--json", a.json, "print JSON instead of text");
}

namespace {

std::string fmt(const char* f, auto... args) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, args...);
  return buf;
}

}  // namespace

int run_danger(const DangerArgs& a, std::ostream& out, std::ostream& err) {
  if (!a.mass_matrix_kg.empty() == a.robot_mass_kg.has_value()) {
    err << "ssm_calc danger: give exactly one of --mass-matrix or --robot-mass\n";
    return 1;
  }
  core::DangerParams p;
  p.weight_distance = a.weights[0];
  p.weight_force = a.weights[1];
  p.weight_accel = a.weights[2];
  p.stop_time_s = a.stop_time_s;
  p.critical_force_n = a.critical_force_n;
  if (!a.body_region.empty()) {
    const core::BodyRegionLimit* lim = core::find_body_region(a.body_region);
    if (!lim) {
      err << "ssm_calc danger: unknown --body-region '" << a.body_region
          << "' (head, hand, arm, back, maxilla, standard)\n";
      return 1;
    }
    p.critical_force_n = lim->force_n;
  }
  p.critical_accel_m_s2 = core::critical_accel_from_hic(a.hic_limit, a.hic_duration_s);
  p.model = a.model == "hic" ? core::ImpactModel::kHicDuration : core::ImpactModel::kMassSpring;
  p.impact.human_mass_kg = a.human_mass_kg;
  p.impact.stiffness_n_m = a.stiffness_n_m;
  p.impact.duration_s = a.hic_duration_s;

  std::optional<core::PrincipalMasses> principal;
  if (!a.mass_matrix_kg.empty()) {
    core::MassMatrix3 m;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) m(i, j) = a.mass_matrix_kg[3 * i + j];
    principal = core::principal_masses(m);
    const Eigen::Vector3d u(a.direction[0], a.direction[1], a.direction[2]);
    const auto m_u = core::effective_mass_kg(m, u);
    if (!principal || !m_u) {
      err << "ssm_calc danger: --mass-matrix must be symmetric positive definite and --direction non-zero\n";
      return 1;
    }
    p.impact.robot_mass_kg = *m_u;
  } else {
    p.impact.robot_mass_kg = *a.robot_mass_kg;
  }
  const core::DangerIndices di = core::danger_indices(p, a.speed_m_s, a.distance_m);
  const double iso = core::iso_two_body_max_speed(p.critical_force_n, p.impact.robot_mass_kg, p.impact.human_mass_kg,
                                                  p.impact.stiffness_n_m);
  std::vector<core::BodyRegionLimit> rows;
  if (a.forces_n.empty()) rows = core::body_region_limits();
  else
    for (double f : a.forces_n) rows.push_back({"", f, "given"});
  const double gain_f = core::impact_force_per_speed(p.model, p.impact);

  std::ostringstream o;
  if (a.json) {
    common::Json j;
    if (principal) j["principal_masses_kg"] = {principal->masses_kg(0), principal->masses_kg(1), principal->masses_kg(2)};
    j["effective_mass_kg"] = p.impact.robot_mass_kg;
    j["human_mass_kg"] = p.impact.human_mass_kg;
    j["stiffness_n_m"] = p.impact.stiffness_n_m;
    j["model"] = a.model;
    j["speed_m_s"] = a.speed_m_s;
    j["distance_m"] = a.distance_m;
    j["critical_force_n"] = p.critical_force_n;
    j["critical_accel_m_s2"] = p.critical_accel_m_s2;
    j["critical_accel_g"] = p.critical_accel_m_s2 / core::kStandardGravity_m_s2;
    j["force_n"] = core::impact_force_n(p.model, p.impact, a.speed_m_s);
    j["accel_m_s2"] = core::impact_accel_m_s2(p.model, p.impact, a.speed_m_s);
    j["indices"] = {{"distance", di.distance}, {"force", di.force}, {"accel", di.accel}, {"weighted", di.weighted}};
    j["max_speed_m_s"] = {{"distance", di.max_speed_distance_m_s},
                          {"force", di.max_speed_force_m_s},
                          {"accel", di.max_speed_accel_m_s},
                          {"weighted", di.max_speed_weighted_m_s},
                          {"iso_two_body", iso}};
    common::Json admissible = common::Json::array();
    for (const auto& row : rows) {
      const double f = row.force_n;
      common::Json mass_kg = common::Json::array();
      for (const double v : a.speeds_m_s)
        mass_kg.push_back(core::admissible_robot_mass_kg(f, v, p.impact.human_mass_kg, p.impact.stiffness_n_m));
      admissible.push_back(
          {{"region", row.region},
           {"force_n", f},
           {"max_speed_m_s", gain_f > 0 ? f / gain_f : INFINITY},
           {"iso_max_speed_m_s",
            core::iso_two_body_max_speed(f, p.impact.robot_mass_kg, p.impact.human_mass_kg, p.impact.stiffness_n_m)},
           {"mass_kg", std::move(mass_kg)}});
    }
    j["admissible"] = std::move(admissible);
    j["speeds_m_s"] = a.speeds_m_s;
    out << common::json_text(j, common::JsonLayout::kIndented) << '\n';
    return 0;
  }
  if (principal)
    o << fmt("principal masses: %.2f %.2f %.2f kg\n", principal->masses_kg(0), principal->masses_kg(1),
             principal->masses_kg(2));
  o << fmt("effective mass M = %.2f kg, body part m = %.2f kg, K = %.0f N/m, model %s\n", p.impact.robot_mass_kg,
           p.impact.human_mass_kg, p.impact.stiffness_n_m, a.model.c_str());
  o << fmt("critical force F_c = %.1f N, critical acceleration a_c = %.1f m/s^2 (%.1f g)\n", p.critical_force_n,
           p.critical_accel_m_s2, p.critical_accel_m_s2 / core::kStandardGravity_m_s2);
  o << fmt("at v_r = %.3f m/s, L_i = %.3f m: F = %.1f N, a = %.1f m/s^2\n", a.speed_m_s, a.distance_m,
           core::impact_force_n(p.model, p.impact, a.speed_m_s), core::impact_accel_m_s2(p.model, p.impact, a.speed_m_s));
  o << fmt("indices: Di_d %.4f  Di_f %.4f  Di_a %.4f  DI %.4f (weights %g %g %g)\n", di.distance, di.force, di.accel,
           di.weighted, p.weight_distance, p.weight_force, p.weight_accel);
  o << fmt("admissible speeds (index <= 1): distance %.4f  force %.4f  accel %.4f  DI %.4f m/s\n",
           di.max_speed_distance_m_s, di.max_speed_force_m_s, di.max_speed_accel_m_s, di.max_speed_weighted_m_s);
  o << fmt("ISO/TS 15066 two-body limit at F_c: %.4f m/s\n", iso);
  o << "\nadmissible effective mass (kg) per speed (m/s), and the largest speed per force:\n";
  o << fmt("%-10s %8s %10s %10s", "region", "F_c (N)", "v_max", "v_iso");
  for (double v : a.speeds_m_s) o << fmt(" %9.2f", v);
  o << "\n";
  for (const auto& r : rows) {
    o << fmt("%-10s %8.1f %10.4f %10.4f", r.region.empty() ? "-" : r.region.c_str(), r.force_n,
             gain_f > 0 ? r.force_n / gain_f : INFINITY,
             core::iso_two_body_max_speed(r.force_n, p.impact.robot_mass_kg, p.impact.human_mass_kg,
                                          p.impact.stiffness_n_m));
    for (double v : a.speeds_m_s)
      o << fmt(" %9.2f", core::admissible_robot_mass_kg(r.force_n, v, p.impact.human_mass_kg, p.impact.stiffness_n_m));
    o << "\n";
  }
  out << o.str();
  return 0;
}

}  // namespace ssm::calc
