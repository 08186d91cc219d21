#include "ssm/core/safety/separation.hpp"

#include <cmath>

namespace ssm::core::inline safety {

SeparationTerms separation_distance(double k_h_m_s, double k_r_m_s, double t_r_s, double a_m_s2,
                                    double c_m) {
  SeparationTerms t;
  t.k_h_m_s = k_h_m_s;
  t.k_r_m_s = k_r_m_s;
  t.t_b_s = k_r_m_s / a_m_s2;
  t.human_term_m = k_h_m_s * (t_r_s + t.t_b_s);
  t.robot_term_m = k_r_m_s * t_r_s;
  t.braking_m = k_r_m_s * k_r_m_s / (2.0 * a_m_s2);
  t.intrusion_m = c_m;
  t.separation_m = t.human_term_m + t.robot_term_m + t.braking_m + t.intrusion_m;
  return t;
}

std::optional<double> max_robot_speed(double k_h_m_s, double t_r_s, double a_m_s2, double c_m,
                                      double budget_m, double robot_age_s) {
  // a2 K^2 + a1 K + a0 = 0 with a2 = 1/(2A), a1 = K_H/A + T_R, a0 = K_H T_R + C - budget.
  const double a1 = k_h_m_s / a_m_s2 + t_r_s + robot_age_s;
  const double a0 = k_h_m_s * t_r_s + c_m - budget_m;
  if (!std::isfinite(a0) || !std::isfinite(a1) || a0 > 0.0) return std::nullopt;
  // Positive root of K^2 + 2A a1 K + 2A a0 = 0, written to avoid cancellation.
  const double p = a_m_s2 * a1;          // half the linear coefficient
  const double q = -2.0 * a_m_s2 * a0;   // >= 0
  if (q == 0.0) return 0.0;
  return q / (p + std::sqrt(p * p + q));
}

}  // namespace ssm::core::safety
