#pragma once
// The robot as circles in the scanners' plane: each named point of the robot
// model (tool, forearm, elbow, base) at the reported joint positions,
// projected onto the floor plane (the robot frame's xy), with its radius and a
// velocity filtered over controller timestamps.
#include <string>
#include <vector>

#include "ssm/core/base/geometry.hpp"
#include "ssm/core/cell/robot_model.hpp"
#include "ssm/core/cell/velocity_filter.hpp"

namespace ssm::core::inline cell {

struct RobotCircle {
  std::string name;
  Point2 centre;
  Velocity2 velocity;
  double radius_m = 0.0;
};

// Positions (velocity zero) of every named point, in model order. q must have
// model.dof() entries.
std::vector<RobotCircle> robot_circle_positions(const RobotModel& model, const Eigen::VectorXd& q);

// Adds filtered velocities to the circles of successive controller samples.
class RobotCircleTracker {
 public:
  RobotCircleTracker(const RobotModel& model, VelocityFilterParams params);

  // Circles at controller time t_s for joint positions q (size dof()).
  // Velocities are zero until two samples with increasing time were seen.
  std::vector<RobotCircle> update(double t_s, const Eigen::VectorXd& q);
  void reset();  // e.g. on reconnect: old samples no longer relate to new ones

 private:
  RobotModel model_;
  std::vector<VelocityFilter> filters_;  // one per named point
};

}  // namespace ssm::core::cell
