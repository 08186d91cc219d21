#pragma once
// The protective separation distance of docs/DESIGN.md#protective-separation-distance (ISO/TS 15066 form):
//
//   S = K_H (T_R + T_B) + K_R T_R + B + C,   T_B = K_R / A,   B = K_R^2 / (2 A)
//
// K_H, K_R in m/s, T_R in s, A in m/s^2, C in m. Pure arithmetic; the choice of
// K_H, K_R and C per mode lives in separation_modes.hpp.
#include <optional>

namespace ssm::core::inline safety {

struct SeparationTerms {
  double k_h_m_s = 0.0;
  double k_r_m_s = 0.0;
  double t_b_s = 0.0;         // T_B = K_R / A
  double human_term_m = 0.0;  // K_H (T_R + T_B)
  double robot_term_m = 0.0;  // K_R T_R
  double braking_m = 0.0;     // B = K_R^2 / (2 A)
  double intrusion_m = 0.0;   // C
  double separation_m = 0.0;  // S, the sum of the four terms above
};

// Requires t_r_s >= 0, a_m_s2 > 0 (checked by the config); speeds >= 0.
SeparationTerms separation_distance(double k_h_m_s, double k_r_m_s, double t_r_s, double a_m_s2,
                                    double c_m);

// The largest robot speed K_R >= 0 with S(K_H, K_R) <= budget_m, in closed form:
// S is the quadratic K_R^2/(2A) + K_R (K_H/A + T_R) + (K_H T_R + C), increasing in
// K_R >= 0, so the answer is its positive root for S = budget_m. Nothing when
// even K_R = 0 does not fit (K_H T_R + C > budget_m). `robot_age_s` adds the
// term K_R * age (the robot's travel since its data was sampled, see
// separation_modes.hpp) to the linear coefficient.
std::optional<double> max_robot_speed(double k_h_m_s, double t_r_s, double a_m_s2, double c_m,
                                      double budget_m, double robot_age_s = 0.0);

}  // namespace ssm::core::safety
