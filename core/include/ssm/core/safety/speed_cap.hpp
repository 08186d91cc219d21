#pragma once
// Slow is a speed cap, not a scale (robot_bridge/README.md): under a limit the
// override is min(1, limit / programmed speed), so a program that is already
// slower than the cap is not slowed further.
#include <algorithm>
#include <cmath>

namespace ssm::core::inline safety {

// Fails closed: a NaN or non-positive limit gives 0 (stand still). A program
// speed of 0 (not moving) gives 1: there is nothing to cap.
inline double slow_override(double limit_m_s, double commanded_speed_m_s) {
  if (!(limit_m_s > 0.0) || std::isnan(commanded_speed_m_s)) return 0.0;
  if (!(commanded_speed_m_s > 0.0)) return 1.0;
  return std::min(1.0, limit_m_s / commanded_speed_m_s);
}

}  // namespace ssm::core::safety
