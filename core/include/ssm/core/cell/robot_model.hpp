#pragma once
// A serial robot as a standard Denavit-Hartenberg chain on a base pose, with
// named points (tool, forearm, elbow, base) that become the robot's circles in
// the scanners' plane. Loaded from config/robots/*.yaml:
//
//   name: rail7
//   base: {x: 0, y: 0, z: 2.4, roll_deg: 0, pitch_deg: 90, yaw_deg: 0}   # frame 0 in the robot frame
//   joints:                          # standard DH: Rz(theta) Tz(d) Tx(a) Rx(alpha)
//     - {name: rail, type: prismatic, theta_deg: 0, d: 0, a: 0, alpha_deg: 90, min: -3, max: 3}
//     - {name: waist, type: revolute, theta_deg: 0, d: 0.089, a: 0, alpha_deg: 90,
//        min_deg: -360, max_deg: 360}
//   home: [...]                      # joint positions (m / deg) of the working posture
//   tcp: {frame: 7, offset: [0, 0, 0.1]}
//   points:                          # frame k = after joint k (0 = base frame)
//     - {name: tool, frame: 7, offset: [0, 0, 0.1], radius_m: 0.10}
//
// Revolute joint values add to theta, prismatic ones to d (SI units: rad, m).
#include <Eigen/Geometry>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "ssm/core/base/config.hpp"

namespace ssm::core::inline cell {

enum class JointType { kRevolute, kPrismatic };

struct DhJoint {
  std::string name;
  JointType type = JointType::kRevolute;
  double theta_rad = 0.0;
  double d_m = 0.0;
  double a_m = 0.0;
  double alpha_rad = 0.0;
  double min = 0.0;  // joint limit, rad or m
  double max = 0.0;
};

struct RobotPoint {
  std::string name;
  int frame = 0;
  Eigen::Vector3d offset_m = Eigen::Vector3d::Zero();
  double radius_m = 0.0;
};

struct RobotModel {
  std::string name;
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  std::vector<DhJoint> joints;
  Eigen::VectorXd home;  // rad / m
  RobotPoint tcp;        // radius unused
  std::vector<RobotPoint> points;

  int dof() const { return static_cast<int>(joints.size()); }
  const RobotPoint* find_point(const std::string& name) const;
};

// The DH transform of one joint at joint value q.
Eigen::Isometry3d dh_transform(const DhJoint& joint, double q);

// Frames 0..n in the robot frame: frames[0] = base, frames[k] after joint k.
std::vector<Eigen::Isometry3d> forward_frames(const RobotModel& model, const Eigen::VectorXd& q);

Eigen::Vector3d point_position(const std::vector<Eigen::Isometry3d>& frames, const RobotPoint& p);
Eigen::Vector3d tcp_position(const RobotModel& model, const Eigen::VectorXd& q);

struct NamedPosition {
  std::string name;
  Eigen::Vector3d position_m;
  double radius_m;
};
// Every named point of the model at joint values q.
std::vector<NamedPosition> point_positions(const RobotModel& model, const Eigen::VectorXd& q);

// 3 x n translational Jacobian of a point (geometric, in the robot frame).
Eigen::Matrix3Xd translational_jacobian(const RobotModel& model, const Eigen::VectorXd& q,
                                        const RobotPoint& p);

// For a rail robot whose first joint is prismatic along the robot frame's x
// axis: the joint values that put the TCP at x = tcp_x_m with the arm at home.
// Nothing when the first joint is no such rail or the rail limit is exceeded.
std::optional<Eigen::VectorXd> rail_joints_for_tcp_x(const RobotModel& model, double tcp_x_m);

// Reads a robot model; every problem is recorded in r.errors().
RobotModel read_robot_model(const config::Reader& r);
// Loads a model file; throws config::ConfigError listing every problem.
RobotModel load_robot_model(const std::filesystem::path& file);

}  // namespace ssm::core::cell
