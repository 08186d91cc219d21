#include "ssm/core/cell/robot_model.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace ssm::core {
namespace {

const char* kRail7 = SSM_SOURCE_DIR "/config/robots/rail7.yaml";

TEST(RobotModel, DhTransformOfOneJoint) {
  // Rz(90) Tz(0.5) Tx(1) Rx(90): origin at (0, 1, 0.5); new z = old -y... rotated by Rz -> -(-x)?
  DhJoint j{"j", JointType::kRevolute, 0.0, 0.5, 1.0, std::numbers::pi / 2, -10, 10};
  const Eigen::Isometry3d t = dh_transform(j, std::numbers::pi / 2);
  EXPECT_NEAR(t.translation().x(), 0.0, 1e-12);
  EXPECT_NEAR(t.translation().y(), 1.0, 1e-12);
  EXPECT_NEAR(t.translation().z(), 0.5, 1e-12);
  // x axis after Rz(90) is +y; Rx(90) turns z onto -y' where y' = -x, so z = +x.
  EXPECT_NEAR(t.linear().col(2).x(), 1.0, 1e-12);
  DhJoint p{"p", JointType::kPrismatic, 0.0, 0.2, 0.0, 0.0, -1, 1};
  EXPECT_NEAR(dh_transform(p, 0.3).translation().z(), 0.5, 1e-12);
}

TEST(RobotModel, Rail7HomePostureAndRail) {
  const RobotModel m = load_robot_model(kRail7);
  ASSERT_EQ(m.dof(), 7);
  EXPECT_EQ(m.joints[0].type, JointType::kPrismatic);
  // At rail 0 the TCP hangs at (0.0783, 0, 1.3708): hand-checked from the UR5
  // chain (reach along +x: -(-0.425 cos60 ... ) see the model file).
  const Eigen::Vector3d tcp = tcp_position(m, m.home);
  EXPECT_NEAR(tcp.x(), 0.078275, 1e-5);
  EXPECT_NEAR(tcp.y(), 0.0, 1e-9);
  EXPECT_NEAR(tcp.z(), 1.37078, 1e-5);
  // The base point rides on the carriage: it moves exactly with the rail.
  Eigen::VectorXd q = m.home;
  q[0] = 1.25;
  const auto frames = forward_frames(m, q);
  EXPECT_NEAR(point_position(frames, *m.find_point("base")).x(), 1.25, 1e-12);
  EXPECT_NEAR(tcp_position(m, q).x(), 1.25 + 0.078275, 1e-5);
}

TEST(RobotModel, RailJointsForTcpX) {
  const RobotModel m = load_robot_model(kRail7);
  const auto q = rail_joints_for_tcp_x(m, -1.0);
  ASSERT_TRUE(q);
  EXPECT_NEAR(tcp_position(m, *q).x(), -1.0, 1e-12);
  EXPECT_NEAR(tcp_position(m, *q).y(), 0.0, 1e-9);
  EXPECT_FALSE(rail_joints_for_tcp_x(m, 10.0));  // beyond the 3 m rail limit
}

TEST(RobotModel, JacobianMatchesFiniteDifferences) {
  const RobotModel m = load_robot_model(kRail7);
  Eigen::VectorXd q = m.home;
  q[3] += 0.3;
  q[5] -= 0.2;
  const RobotPoint& tool = *m.find_point("tool");
  const Eigen::Matrix3Xd jac = translational_jacobian(m, q, tool);
  const double h = 1e-6;
  for (int i = 0; i < m.dof(); ++i) {
    Eigen::VectorXd qp = q, qm = q;
    qp[i] += h;
    qm[i] -= h;
    const Eigen::Vector3d fd =
        (point_position(forward_frames(m, qp), tool) - point_position(forward_frames(m, qm), tool)) / (2 * h);
    EXPECT_LT((fd - jac.col(i)).norm(), 1e-6) << "joint " << i;
  }
  EXPECT_NEAR(jac.col(0).x(), 1.0, 1e-12);  // the rail moves the tool along x
}

TEST(RobotModel, ProblemsAreListedByKey) {
  config::Errors errors;
  const YAML::Node root = YAML::Load(R"(
name: bad
base: {x: 0, y: 0, z: 0, roll_deg: 0, pitch_deg: 0, yaw_deg: 0}
joints:
  - {name: j1, type: spring, theta_deg: 0, d: 0, a: 0, alpha_deg: 0, min_deg: 10, max_deg: -10}
home: [0, 0]
tcp: {frame: 4, offset: [0, 0]}
points:
  - {name: tool, frame: 1, offset: [0, 0, 0], radius_m: 0.1}
)");
  read_robot_model(config::Reader(root, "", errors));
  const std::string all = errors.to_string();
  EXPECT_NE(all.find("joints[0].type: must be one of revolute|prismatic"), std::string::npos) << all;
  EXPECT_NE(all.find("joints[0].max: joint limits"), std::string::npos) << all;
  EXPECT_NE(all.find("home: needs one value per joint"), std::string::npos) << all;
  EXPECT_NE(all.find("tcp.frame: must be in 0..1"), std::string::npos) << all;
  EXPECT_NE(all.find("tcp.offset: must be [x, y, z]"), std::string::npos) << all;
  EXPECT_NE(all.find("needs a point named 'forearm'"), std::string::npos) << all;
}

}  // namespace
}  // namespace ssm::core
