#include <cmath>
#include <cstdio>
#include <ostream>

#include "ssm/common/json_writer.hpp"
#include "ssm/core/safety/separation.hpp"
#include "tools/ssm_calc/calc.hpp"

namespace ssm::calc {

void add_separation(CLI::App& sub, SeparationArgs& a) {
  sub.add_option("--kh", a.k_h_m_s, "K_H, human speed (m/s)")->required()->check(CLI::NonNegativeNumber);
  sub.add_option("--kr", a.k_r_m_s, "K_R, robot speed (m/s)")->required()->check(CLI::NonNegativeNumber);
  sub.add_option("--tr", a.t_r_s, "T_R, reaction time (s)")->required()->check(CLI::NonNegativeNumber);
  sub.add_option("--a", a.a_m_s2, "A, worst-case deceleration (m/s^2, > 0)")->required()->check(CLI::PositiveNumber);
  sub.add_option("--c", a.c_m, "C = C_H + C_R, intrusion regions (m)")->required()->check(CLI::NonNegativeNumber);
  sub.add_flag("--json", a.json, "print JSON instead of text");
}

int run_separation(const SeparationArgs& a, std::ostream& out, std::ostream&) {
  const core::SeparationTerms s = core::separation_distance(a.k_h_m_s, a.k_r_m_s, a.t_r_s, a.a_m_s2, a.c_m);
  if (a.json) {
    const common::Json j = {{"separation_m", s.separation_m}, {"human_term_m", s.human_term_m},
                            {"robot_term_m", s.robot_term_m}, {"braking_m", s.braking_m},
                            {"intrusion_m", s.intrusion_m},   {"t_b_s", s.t_b_s},
                            {"k_h_m_s", a.k_h_m_s},           {"k_r_m_s", a.k_r_m_s},
                            {"t_r_s", a.t_r_s},               {"a_m_s2", a.a_m_s2}};
    out << common::json_text(j, common::JsonLayout::kIndented) << '\n';
    return 0;
  }
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "S = %.4f m\n"
                "  K_H (T_R + T_B) = %g * (%g + %.4f) = %.4f m   (human term)\n"
                "  K_R T_R         = %g * %g = %.4f m   (robot term)\n"
                "  B = K_R^2/(2A)  = %.4f m   (braking)\n"
                "  C               = %.4f m   (intrusion)\n"
                "T_B = K_R / A = %.4f s\n",
                s.separation_m, a.k_h_m_s, a.t_r_s, s.t_b_s, s.human_term_m, a.k_r_m_s, a.t_r_s, s.robot_term_m,
                s.braking_m, s.intrusion_m, s.t_b_s);
  out << buf;
  return 0;
}

}  // namespace ssm::calc
