#include "ssm/core/safety/separation_modes.hpp"

#include <algorithm>
#include <cmath>

namespace ssm::core::inline safety {

double max_eigenvalue(const Eigen::Matrix2d& m) {
  const double a = m(0, 0), d = m(1, 1), b = 0.5 * (m(0, 1) + m(1, 0));
  const double half = 0.5 * (a - d);
  return std::max(0.0, 0.5 * (a + d) + std::sqrt(half * half + b * b));
}

PairGeometry pair_geometry(Point2 p_h, Velocity2 v_h, Point2 p_r, Velocity2 v_r) {
  PairGeometry g;
  const Point2 p = p_h - p_r;
  g.distance_m = norm(p);
  if (g.distance_m > 0.0) {
    g.u = (1.0 / g.distance_m) * p;
    g.human_closing_m_s = -(v_h.vx_m_s * g.u.x_m + v_h.vy_m_s * g.u.y_m);
    g.robot_closing_m_s = v_r.vx_m_s * g.u.x_m + v_r.vy_m_s * g.u.y_m;
  } else {
    // Coincident centres: no direction, so assume each speed points at the other.
    g.u = {1.0, 0.0};
    g.human_closing_m_s = speed(v_h);
    g.robot_closing_m_s = speed(v_r);
  }
  g.closing_m_s = g.human_closing_m_s + g.robot_closing_m_s;
  g.time_to_contact_s = g.closing_m_s > 0.0 ? g.distance_m / g.closing_m_s : -1.0;
  return g;
}

PairBasis pair_basis(const MonitorConfig& cfg, const HumanSample& h, Point2 p_r, Velocity2 v_r,
                     double robot_radius_m, double robot_age_s, double extra_margin_m) {
  PairBasis b;
  b.geom = pair_geometry(h.position, h.velocity, p_r, v_r);
  b.robot_age_s = robot_age_s;
  const double k = cfg.k_sigma;
  if (h.unseen || cfg.mode == SeparationMode::kStatic) {
    b.k_h_m_s = b.k_h_nominal_m_s = cfg.k_h_static_m_s;
  } else if (cfg.mode == SeparationMode::kDynamic) {
    b.k_h_nominal_m_s = std::max(cfg.human_speed_floor_m_s, speed(h.velocity));
    b.k_h_m_s = std::max(cfg.human_speed_floor_m_s,
                         speed(h.velocity) + k * std::sqrt(max_eigenvalue(h.velocity_cov)));
  } else {
    const Eigen::Vector2d u(b.geom.u.x_m, b.geom.u.y_m);
    const double sigma_u = std::sqrt(std::max(0.0, u.dot(h.velocity_cov * u)));
    b.k_h_nominal_m_s = std::max(cfg.human_speed_floor_m_s, b.geom.human_closing_m_s);
    b.k_h_m_s = std::max(cfg.human_speed_floor_m_s, b.geom.human_closing_m_s + k * sigma_u);
  }
  b.robot_measured_m_s = cfg.mode == SeparationMode::kDirectional
                             ? std::max(0.0, b.geom.robot_closing_m_s)
                             : speed(v_r);
  b.c_nominal_m = std::max(cfg.c_h_m, h.radius_m) + std::max(cfg.c_r_m, robot_radius_m);
  b.c_base_m = b.c_nominal_m + k * std::sqrt(max_eigenvalue(h.position_cov)) +
               b.k_h_m_s * h.age_s + extra_margin_m;
  return b;
}

double robot_speed(SeparationMode mode, double measured_m_s, double v_m_s, SpeedChange change) {
  switch (change) {
    case SpeedChange::kRelease: return std::max(v_m_s, measured_m_s);
    case SpeedChange::kSame:
      return mode == SeparationMode::kStatic ? std::max(v_m_s, measured_m_s) : measured_m_s;
    case SpeedChange::kReduction: return v_m_s;
  }
  return std::max(v_m_s, measured_m_s);
}

SeparationTerms pair_separation(const MonitorConfig& cfg, const PairBasis& b, double k_r_m_s) {
  return separation_distance(b.k_h_m_s, k_r_m_s, cfg.t_r_s, cfg.a_m_s2,
                             b.c_base_m + k_r_m_s * b.robot_age_s);
}

double pair_uncertainty_m(const MonitorConfig& cfg, const PairBasis& b, double k_r_m_s,
                          const SeparationTerms& s) {
  const SeparationTerms nominal =
      separation_distance(b.k_h_nominal_m_s, k_r_m_s, cfg.t_r_s, cfg.a_m_s2, b.c_nominal_m);
  return std::max(0.0, s.separation_m - nominal.separation_m);
}

std::optional<double> pair_max_speed(const MonitorConfig& cfg, const PairBasis& b, double budget_m) {
  return max_robot_speed(b.k_h_m_s, cfg.t_r_s, cfg.a_m_s2, b.c_base_m, budget_m, b.robot_age_s);
}

}  // namespace ssm::core::safety
