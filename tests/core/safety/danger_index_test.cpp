#include "ssm/core/safety/danger_index.hpp"

#include <gtest/gtest.h>

namespace ssm::core {

namespace {
MassMatrix3 puma_m_v() {
  MassMatrix3 m;
  m << 7.7, -0.2, -1.8, -0.2, 30.0, -0.3, -1.8, -0.3, 39.0;
  return m;
}
}  // namespace

// docs/DESIGN.md#danger-index: principal masses about 39.1, 30.0 and 7.6 kg. Check by hand: the
// trace 76.7 equals their sum (39.1 + 30.0 + 7.6 = 76.7).
TEST(DangerIndex, PumaPrincipalMasses) {
  const auto pm = principal_masses(puma_m_v());
  ASSERT_TRUE(pm);
  EXPECT_NEAR(pm->masses_kg(0), 39.1, 0.05);
  EXPECT_NEAR(pm->masses_kg(1), 30.0, 0.05);
  EXPECT_NEAR(pm->masses_kg(2), 7.6, 0.05);
  EXPECT_NEAR(pm->masses_kg.sum(), 76.7, 1e-9);
  // Along a principal direction the effective mass is that principal mass.
  EXPECT_NEAR(*effective_mass_kg(puma_m_v(), pm->directions.col(0)), pm->masses_kg(0), 1e-9);
  EXPECT_NEAR(*effective_mass_kg(puma_m_v(), pm->directions.col(2)), pm->masses_kg(2), 1e-9);
}

TEST(DangerIndex, EffectiveMassIsBoundedByThePrincipalMasses) {
  const auto pm = principal_masses(puma_m_v());
  for (const Eigen::Vector3d& u : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(1, 1, 0), Eigen::Vector3d(0.3, -2, 1)}) {
    const double m_u = *effective_mass_kg(puma_m_v(), u);
    EXPECT_LE(m_u, pm->masses_kg(0) + 1e-9);
    EXPECT_GE(m_u, pm->masses_kg(2) - 1e-9);
  }
  // Diagonal matrix: 1/m_u = u^T M^-1 u exactly. u = (1,1,0)/sqrt2, M = diag(10, 40, 5):
  // 1/m = 0.5/10 + 0.5/40 = 0.0625 -> 16 kg.
  MassMatrix3 d = MassMatrix3::Zero();
  d.diagonal() << 10, 40, 5;
  EXPECT_NEAR(*effective_mass_kg(d, {1, 1, 0}), 16.0, 1e-12);
  EXPECT_FALSE(effective_mass_kg(d, {0, 0, 0}));
  d(0, 0) = -1;
  EXPECT_FALSE(effective_mass_kg(d, {1, 0, 0}));
}

// M(q) = diag(2, 8), J_v = [[1, 0], [0, 1], [1, 1]] -> J M^-1 J^T is singular (rank 2),
// so no M_v; with a 3-dof robot M(q) = diag(2, 4, 8), J = I: M_v = diag(2, 4, 8).
TEST(DangerIndex, OperationalMassMatrixFromJointSpace) {
  Eigen::MatrixXd m_q = Eigen::Vector3d(2, 4, 8).asDiagonal();
  Eigen::Matrix3Xd j = Eigen::Matrix3d::Identity();
  const auto m_v = operational_mass_matrix(m_q, j);
  ASSERT_TRUE(m_v);
  EXPECT_NEAR((*m_v)(1, 1), 4.0, 1e-12);
  // A joint that moves the point twice as fast halves... quarters the mass: J = diag(2, 1, 1).
  j(0, 0) = 2.0;
  EXPECT_NEAR((*operational_mass_matrix(m_q, j))(0, 0), 0.5, 1e-12);
  Eigen::MatrixXd m2 = Eigen::Vector2d(2, 8).asDiagonal();
  Eigen::Matrix3Xd j2(3, 2);
  j2 << 1, 0, 0, 1, 1, 1;
  EXPECT_FALSE(operational_mass_matrix(m2, j2));
  EXPECT_FALSE(operational_mass_matrix(m2, Eigen::Matrix3Xd::Identity(3, 3)));  // sizes disagree
}

TEST(DangerIndex, IndicesAndSafeSpeeds) {
  DangerParams p;
  p.weight_distance = 0.5;
  p.weight_force = 0.3;
  p.weight_accel = 0.2;
  p.stop_time_s = 0.5;
  p.critical_force_n = 130.0;
  p.critical_accel_m_s2 = critical_accel_from_hic(250.0, 0.025);
  p.impact = {40.0, 5.0, 250e3, 0.025};
  const auto di = danger_indices(p, 0.1, 2.0);
  EXPECT_NEAR(di.distance, 0.1 * 0.5 / 2.0, 1e-12);  // L_c / L_i = 0.05 / 2
  EXPECT_NEAR(di.force, 0.1 * 2981.42 / 130.0, 1e-4);
  EXPECT_NEAR(di.max_speed_force_m_s, 0.0436, 1e-4);
  EXPECT_NEAR(di.max_speed_accel_m_s, 0.655, 1e-3);
  EXPECT_NEAR(di.max_speed_distance_m_s, 4.0, 1e-12);  // L_i / T_i
  EXPECT_NEAR(di.weighted, 0.5 * di.distance + 0.3 * di.force + 0.2 * di.accel, 1e-12);
  // At the weighted safe speed the weighted index is exactly 1.
  EXPECT_NEAR(danger_indices(p, di.max_speed_weighted_m_s, 2.0).weighted, 1.0, 1e-12);
}

}  // namespace ssm::core
