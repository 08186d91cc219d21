#pragma once
// K_H, K_R and C of one human x robot-circle pair in each mode, with the
// uncertainty and data-age terms (ssm_monitor/README.md derives them):
//
//   static       K_H = k_h_static                      (constant bound, no velocity noise)
//   dynamic      K_H = max(floor, |v_h| + k sigma_v,max)
//   directional  K_H = max(floor, v_hc + k sigma_v,u)    v_hc = -(v_h . u), u = (p_h - p_r)/|p|
//   C = max(C_H, r_h) + max(C_R, r_r) + k sigma_p,max + K_H age_tracks + K_R age_robot + extra
//
// The robot's speed K_R depends on the speed v the decision under evaluation
// would allow and how it compares with what is allowed now (robot_speed()).
// Closing speed is split, never netted: the human's part enters K_H and the
// robot's part K_R, each clamped at >= 0, so a receding human cannot cancel
// the robot's own reaction and braking terms (and vice versa).
#include <Eigen/Core>

#include <optional>

#include "ssm/core/base/geometry.hpp"
#include "ssm/core/safety/monitor_config.hpp"
#include "ssm/core/safety/separation.hpp"

namespace ssm::core::inline safety {

// How a candidate speed limit compares with the one in force.
enum class SpeedChange { kReduction, kSame, kRelease };

struct HumanSample {
  Point2 position;
  Velocity2 velocity;
  double radius_m = 0.0;
  Eigen::Matrix2d position_cov = Eigen::Matrix2d::Zero();  // m^2
  Eigen::Matrix2d velocity_cov = Eigen::Matrix2d::Zero();  // m^2/s^2
  double age_s = 0.0;
  bool unseen = false;  // a person assumed at an occluded region's edge: static K_H
};

struct PairGeometry {
  double distance_m = 0.0;       // D, centre distance
  Point2 u;                      // unit vector robot -> human
  double human_closing_m_s = 0;  // -(v_h . u), > 0 when the human approaches
  double robot_closing_m_s = 0;  // v_r . u, > 0 when the robot approaches
  double closing_m_s = 0;        // v_c = -(v . u), v = v_h - v_r
  double time_to_contact_s = -1; // D / v_c when v_c > 0, else -1
};
PairGeometry pair_geometry(Point2 p_h, Velocity2 v_h, Point2 p_r, Velocity2 v_r);

// The parts of a pair that do not depend on the robot speed being evaluated.
struct PairBasis {
  PairGeometry geom;
  double k_h_m_s = 0.0;          // with uncertainty
  double k_h_nominal_m_s = 0.0;  // without
  double c_base_m = 0.0;         // C without the K_R age term
  double c_nominal_m = 0.0;      // radii and C_H + C_R only
  double robot_measured_m_s = 0.0;  // |v_r| (static, dynamic) or max(0, v_r . u) (directional)
  double robot_age_s = 0.0;
};
PairBasis pair_basis(const MonitorConfig& cfg, const HumanSample& h, Point2 p_r, Velocity2 v_r,
                     double robot_radius_m, double robot_age_s, double extra_margin_m);

// K_R for a candidate limit v (m/s):
//   release   (v above the limit in force, e.g. resuming from STOP): max(v, measured)
//             - never the zero speed of a stopped robot;
//   same      static: max(v, measured); dynamic/directional: the measured speed;
//   reduction (a lower cap): v, as in static mode - the robot obeys within T_R.
double robot_speed(SeparationMode mode, double measured_m_s, double v_m_s, SpeedChange change);

// S and its terms at robot speed k_r (C includes K_R * robot age).
SeparationTerms pair_separation(const MonitorConfig& cfg, const PairBasis& b, double k_r_m_s);
// Part of S due to covariance, data age and the degraded margin (>= 0).
double pair_uncertainty_m(const MonitorConfig& cfg, const PairBasis& b, double k_r_m_s,
                          const SeparationTerms& s);
// Closed-form largest K_R with S <= budget (nothing when none).
std::optional<double> pair_max_speed(const MonitorConfig& cfg, const PairBasis& b, double budget_m);

// Largest eigenvalue of a symmetric 2x2 (closed form; 0 for negative input).
double max_eigenvalue(const Eigen::Matrix2d& m);

}  // namespace ssm::core::safety
