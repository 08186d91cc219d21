#include "ssm/core/safety/impact_model.hpp"

#include <cmath>
#include <limits>

namespace ssm::core::inline safety {

namespace {
double mass_ratio_root(const ImpactParams& p) {
  return std::sqrt(p.robot_mass_kg / (p.robot_mass_kg + p.human_mass_kg));
}
}  // namespace

double impact_accel_per_speed(ImpactModel model, const ImpactParams& p) {
  const double ratio = p.robot_mass_kg / p.human_mass_kg;
  if (model == ImpactModel::kMassSpring) {
    const double w_n = std::sqrt(p.stiffness_n_m / p.robot_mass_kg);
    return ratio * w_n * mass_ratio_root(p);
  }
  return 2.0 * ratio * mass_ratio_root(p) / p.duration_s;
}

double impact_force_per_speed(ImpactModel model, const ImpactParams& p) {
  return p.human_mass_kg * impact_accel_per_speed(model, p);
}

double critical_accel_from_hic(double hic_limit, double duration_s) {
  return kStandardGravity_m_s2 * std::pow(hic_limit / duration_s, 1.0 / 2.5);
}

double iso_two_body_max_speed(double critical_force_n, double robot_mass_kg,
                              double human_mass_kg, double stiffness_n_m) {
  const double mu = robot_mass_kg * human_mass_kg / (robot_mass_kg + human_mass_kg);
  return critical_force_n / std::sqrt(mu * stiffness_n_m);
}

double admissible_robot_mass_kg(double critical_force_n, double v0_m_s, double human_mass_kg,
                                double stiffness_n_m) {
  if (v0_m_s <= 0.0) return std::numeric_limits<double>::infinity();
  // v0^2 K M^2 - F^2 M - F^2 m = 0, positive root.
  const double a = v0_m_s * v0_m_s * stiffness_n_m;
  const double f2 = critical_force_n * critical_force_n;
  return (f2 + std::sqrt(f2 * f2 + 4.0 * a * f2 * human_mass_kg)) / (2.0 * a);
}

const std::vector<BodyRegionLimit>& body_region_limits() {
  static const std::vector<BodyRegionLimit> table = {
      {"head", 130.0, "pain"},       {"hand", 140.0, "pain"},
      {"arm", 180.0, "pain"},        {"back", 240.0, "pain"},
      {"maxilla", 660.0, "fracture"}, {"standard", 150.0, "standard"},
  };
  return table;
}

const BodyRegionLimit* find_body_region(std::string_view region) {
  for (const auto& r : body_region_limits())
    if (r.region == region) return &r;
  return nullptr;
}

}  // namespace ssm::core::safety
