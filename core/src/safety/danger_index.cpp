#include "ssm/core/safety/danger_index.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <cmath>
#include <limits>

namespace ssm::core::inline safety {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

bool symmetric(const MassMatrix3& m) { return (m - m.transpose()).norm() <= 1e-9 * (1.0 + m.norm()); }

double speed_for_unit_index(double index_per_speed) {
  return index_per_speed > 0.0 ? 1.0 / index_per_speed : kInf;
}
}  // namespace

std::optional<double> effective_mass_kg(const MassMatrix3& m_v_kg, const Eigen::Vector3d& u) {
  const double n = u.norm();
  if (!(n > 0.0) || !m_v_kg.allFinite() || !symmetric(m_v_kg)) return std::nullopt;
  const Eigen::LLT<MassMatrix3> llt(m_v_kg);
  if (llt.info() != Eigen::Success) return std::nullopt;  // not positive definite
  const Eigen::Vector3d un = u / n;
  const double inv = un.dot(llt.solve(un));
  if (!(inv > 0.0)) return std::nullopt;
  return 1.0 / inv;
}

std::optional<MassMatrix3> operational_mass_matrix(const Eigen::MatrixXd& m_q,
                                                   const Eigen::Matrix3Xd& j_v) {
  if (m_q.rows() != m_q.cols() || m_q.rows() != j_v.cols() || m_q.rows() == 0) return std::nullopt;
  const Eigen::LLT<Eigen::MatrixXd> llt(m_q);
  if (llt.info() != Eigen::Success) return std::nullopt;
  const MassMatrix3 inv_m_v = j_v * llt.solve(j_v.transpose());  // J M^-1 J^T
  // Singular when J_v has lost rank (the point cannot move in some direction).
  const Eigen::SelfAdjointEigenSolver<MassMatrix3> es(0.5 * (inv_m_v + inv_m_v.transpose()));
  const Eigen::Vector3d ev = es.eigenvalues();
  if (es.info() != Eigen::Success || !(ev(0) > 1e-12 * ev(2))) return std::nullopt;
  return MassMatrix3(es.eigenvectors() * ev.cwiseInverse().asDiagonal() * es.eigenvectors().transpose());
}

std::optional<PrincipalMasses> principal_masses(const MassMatrix3& m_v_kg) {
  if (!m_v_kg.allFinite() || !symmetric(m_v_kg)) return std::nullopt;
  const Eigen::SelfAdjointEigenSolver<MassMatrix3> es(m_v_kg);
  if (es.info() != Eigen::Success || !(es.eigenvalues()(0) > 0.0)) return std::nullopt;
  PrincipalMasses pm;
  for (int i = 0; i < 3; ++i) {  // the solver sorts ascending
    pm.masses_kg(i) = es.eigenvalues()(2 - i);
    pm.directions.col(i) = es.eigenvectors().col(2 - i);
  }
  return pm;
}

DangerIndices danger_indices(const DangerParams& p, double v_r_m_s, double distance_m) {
  // Per m/s of robot speed:
  const double d1 = distance_m > 0.0 ? p.stop_time_s / distance_m : kInf;
  const double f1 = impact_force_per_speed(p.model, p.impact) / p.critical_force_n;
  const double a1 = impact_accel_per_speed(p.model, p.impact) / p.critical_accel_m_s2;
  const double w1 = p.weight_distance * d1 + p.weight_force * f1 + p.weight_accel * a1;
  DangerIndices di;
  const auto scaled = [&](double per_speed) {
    return per_speed == kInf ? (v_r_m_s > 0.0 ? kInf : 0.0) : per_speed * v_r_m_s;
  };
  di.distance = scaled(d1);
  di.force = scaled(f1);
  di.accel = scaled(a1);
  di.weighted = scaled(w1);
  di.max_speed_distance_m_s = speed_for_unit_index(d1);
  di.max_speed_force_m_s = speed_for_unit_index(f1);
  di.max_speed_accel_m_s = speed_for_unit_index(a1);
  di.max_speed_weighted_m_s = speed_for_unit_index(w1);
  return di;
}

}  // namespace ssm::core::safety
