#include "ssm/core/cell/robot_circles.hpp"

#include <cassert>

namespace ssm::core::inline cell {

std::vector<RobotCircle> robot_circle_positions(const RobotModel& model, const Eigen::VectorXd& q) {
  assert(q.size() == model.dof());
  const auto frames = forward_frames(model, q);
  std::vector<RobotCircle> out;
  out.reserve(model.points.size());
  for (const RobotPoint& p : model.points) {
    const Eigen::Vector3d pos = point_position(frames, p);
    // The scanners' plane is horizontal: projecting drops z.
    out.push_back({p.name, {pos.x(), pos.y()}, {}, p.radius_m});
  }
  return out;
}

RobotCircleTracker::RobotCircleTracker(const RobotModel& model, VelocityFilterParams params)
    : model_(model), filters_(model.points.size(), VelocityFilter(params)) {}

std::vector<RobotCircle> RobotCircleTracker::update(double t_s, const Eigen::VectorXd& q) {
  std::vector<RobotCircle> circles = robot_circle_positions(model_, q);
  for (std::size_t i = 0; i < circles.size(); ++i) {
    filters_[i].update(t_s, circles[i].centre);
    circles[i].velocity = filters_[i].velocity();
  }
  return circles;
}

void RobotCircleTracker::reset() {
  for (auto& f : filters_) f.reset();
}

}  // namespace ssm::core::cell
