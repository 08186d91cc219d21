#pragma once
// Danger index of docs/DESIGN.md#danger-index (distance, force and acceleration indices,
// weighted sum) and the effective mass it needs.
//
//   DI = a_d Di_d + a_f Di_f + a_a Di_a   (safe while DI <= 1)
//   Di_d = L_c / L_i,  L_c = v_r T_i      (T_i stop time, L_i current distance)
//   Di_f = F_i / F_c,  Di_a = a_i / a_c   (impact_model.hpp for F_i, a_i)
//
// Every index is linear in the robot speed v_r, so the largest speed that keeps
// an index (or the weighted DI) at or below 1 is 1 / (index per m/s).
#include <Eigen/Core>

#include <optional>

#include "ssm/core/safety/impact_model.hpp"

namespace ssm::core::inline safety {

using MassMatrix3 = Eigen::Matrix3d;

// 1 / m_u = u^T M_v^-1 u for the unit direction u (normalised here). Nothing
// when M_v is not symmetric positive definite or u is zero.
std::optional<double> effective_mass_kg(const MassMatrix3& m_v_kg, const Eigen::Vector3d& u);

// M_v = (J_v M(q)^-1 J_v^T)^-1 from the joint-space mass matrix M(q) (n x n) and
// the translational Jacobian J_v (3 x n) of the robot point. Nothing when a
// matrix is singular or the sizes disagree.
std::optional<MassMatrix3> operational_mass_matrix(const Eigen::MatrixXd& m_q,
                                                   const Eigen::Matrix3Xd& j_v);

// Principal masses of M_v (its eigenvalues, largest first) and their directions;
// they bound m_u for every u: min <= m_u <= max.
struct PrincipalMasses {
  Eigen::Vector3d masses_kg;  // descending
  Eigen::Matrix3d directions; // column i belongs to masses_kg(i)
};
std::optional<PrincipalMasses> principal_masses(const MassMatrix3& m_v_kg);

struct DangerParams {
  double weight_distance = 1.0;  // a_d
  double weight_force = 1.0;     // a_f
  double weight_accel = 1.0;     // a_a
  double stop_time_s = 0.0;      // T_i
  double critical_force_n = 0.0; // F_c
  double critical_accel_m_s2 = 0.0;  // a_c
  ImpactModel model = ImpactModel::kMassSpring;
  ImpactParams impact;           // M, m, K, dt
};

struct DangerIndices {
  double distance = 0.0;   // Di_d
  double force = 0.0;      // Di_f
  double accel = 0.0;      // Di_a
  double weighted = 0.0;   // DI
  // Largest robot speeds keeping each index <= 1 (m/s; infinity when unbounded).
  double max_speed_distance_m_s = 0.0;
  double max_speed_force_m_s = 0.0;
  double max_speed_accel_m_s = 0.0;
  double max_speed_weighted_m_s = 0.0;
};

// Indices for robot speed v_r (m/s, >= 0) at current distance L_i (m, > 0).
DangerIndices danger_indices(const DangerParams& p, double v_r_m_s, double distance_m);

}  // namespace ssm::core::safety
