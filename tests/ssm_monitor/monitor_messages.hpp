#pragma once
// LCM inputs for the monitor shared by its app test (memq://) and monitor_feed
// (the integration test's driver over real LCM).
#include <cstdint>

#include "ssm/robot_circles_t.hpp"
#include "ssm/track_list_t.hpp"

namespace ssm::test {

// One stationary "tool" circle at the origin, radius 0.1 m, full override.
inline ssm::robot_circles_t still_tool(std::int64_t utime, double commanded_speed_m_s) {
  ssm::robot_circles_t m{};
  m.utime = utime;
  m.commanded_speed_m_s = commanded_speed_m_s;
  m.speed_override = 1.0;
  m.motion_state = 0;
  ssm::robot_circle_t c{};
  c.name = "tool";
  c.radius_m = 0.1;
  m.circles.push_back(c);
  m.ncircles = 1;
  return m;
}

// A confirmed two-legged track at (x, 0), at rest, no covariance.
inline ssm::track_t confirmed_person(std::int32_t id, double x_m, double radius_m) {
  ssm::track_t t{};
  t.id = id;
  t.state = ssm::track_t::STATE_CONFIRMED;
  t.x_m = x_m;
  t.radius_m = radius_m;
  t.leg_count = 2;
  return t;
}

}  // namespace ssm::test
