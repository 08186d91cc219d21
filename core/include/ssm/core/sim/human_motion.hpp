#pragma once
// Simulated people: a body centre moving along a time-keyed path, and two
// legs (the circles a scanner at knee height sees). Pure: time is an argument.
//
// The centre is linearly interpolated between path points; before the first
// time the human waits at the first point, after the last at the last. Legs
// stand side by side, perpendicular to the walking direction, leg_spacing_m
// apart (centre to centre); a human standing still keeps its last heading
// (before it first moves: the heading of its first move). A walker's legs also
// swing along the heading in a gait whose stride grows with speed; a
// mannequin's legs are rigid.
#include <array>
#include <string>
#include <vector>

#include "ssm/core/base/geometry.hpp"

namespace ssm::core::inline sim {

enum class HumanKind { kMannequin, kWalker };

struct PathPoint {
  double t_s = 0.0;
  Point2 position;
};

struct HumanSpec {
  int id = 0;
  HumanKind kind = HumanKind::kMannequin;
  double leg_radius_m = 0.0;
  double leg_spacing_m = 0.0;
  std::vector<PathPoint> path;  // at least one point, strictly increasing t_s
};

// Gait of a walker: stride length = kStridePerSpeed_s x speed (m), one full
// cycle (two steps) per kGaitPeriod_s.
inline constexpr double kStridePerSpeed_s = 0.5;
inline constexpr double kGaitPeriod_s = 1.0;

struct HumanState {
  Point2 centre;
  Velocity2 velocity;
  double heading_rad = 0.0;
  std::array<Circle, 2> legs;  // [0] left of the heading, [1] right
};

HumanState human_state_at(const HumanSpec& h, double t_s);

}  // namespace ssm::core::sim
