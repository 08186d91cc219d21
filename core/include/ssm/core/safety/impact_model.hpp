#pragma once
// Impact of a robot of effective mass M (kg) on a body part of mass m (kg)
// through an interface of stiffness K (N/m) at speed v0 (m/s), docs/DESIGN.md#impact-model.
//
// Mass-spring model (the danger-index paper):
//   w_n = sqrt(K / M)
//   a_h = (M / m) v0 w_n sqrt(M / (M + m))        peak body-part acceleration, m/s^2
//   F   = M v0 w_n sqrt(M / (M + m))   (= m a_h)  peak force, N
// HIC-duration variant (impact lasting dt seconds):
//   a_h = 2 v0 (M / m) sqrt(M / (M + m)) / dt,    F = m a_h
// Critical acceleration from a HIC limit:  a_c = g (HIC_c / dt)^(1/2.5)
// ISO/TS 15066 two-body model:             v_max = F_c / sqrt(mu K), mu = M m / (M + m)
//
// Every peak value is linear in v0, so each model is a gain per m/s and the
// largest admissible speed is the limit divided by that gain.
#include <string>
#include <string_view>
#include <vector>

namespace ssm::core::inline safety {

inline constexpr double kStandardGravity_m_s2 = 9.80665;

enum class ImpactModel { kMassSpring, kHicDuration };

struct ImpactParams {
  double robot_mass_kg = 0.0;   // M, effective mass along the impact direction
  double human_mass_kg = 0.0;   // m, body-part mass
  double stiffness_n_m = 0.0;   // K
  double duration_s = 0.0;      // dt, HIC-duration variant only
};

// Peak acceleration (m/s^2) and force (N) per m/s of impact speed.
double impact_accel_per_speed(ImpactModel model, const ImpactParams& p);
double impact_force_per_speed(ImpactModel model, const ImpactParams& p);

inline double impact_accel_m_s2(ImpactModel model, const ImpactParams& p, double v0_m_s) {
  return impact_accel_per_speed(model, p) * v0_m_s;
}
inline double impact_force_n(ImpactModel model, const ImpactParams& p, double v0_m_s) {
  return impact_force_per_speed(model, p) * v0_m_s;
}

// a_c = g (HIC_c / dt)^(1/2.5), m/s^2.
double critical_accel_from_hic(double hic_limit, double duration_s);

// ISO/TS 15066 two-body transient contact limit, m/s.
double iso_two_body_max_speed(double critical_force_n, double robot_mass_kg,
                              double human_mass_kg, double stiffness_n_m);

// Effective mass for which a given speed keeps the peak force at F_c, kg: the
// inverse of the force models in M. Mass-spring: F = v0 sqrt(K) M / sqrt(M + m),
// so F^2 (M + m) = v0^2 K M^2 (a quadratic in M). Infinite when any mass is
// admissible (v0 == 0).
double admissible_robot_mass_kg(double critical_force_n, double v0_m_s, double human_mass_kg,
                                double stiffness_n_m);

struct BodyRegionLimit {
  std::string region;
  double force_n = 0.0;
  std::string basis;  // "pain", "fracture", "standard"
};

// Critical forces of docs/DESIGN.md#impact-model: pain thresholds (head 130 N, hand 140 N,
// arm 180 N, back 240 N), maxilla fracture 660 N, the 150 N limit of the standard.
const std::vector<BodyRegionLimit>& body_region_limits();
// Nullptr when the region is not in the table.
const BodyRegionLimit* find_body_region(std::string_view region);

}  // namespace ssm::core::safety
