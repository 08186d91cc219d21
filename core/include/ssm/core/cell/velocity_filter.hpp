#pragma once
// Velocity of a point in the plane from its positions at device timestamps:
// finite differences through a first-order low-pass,
//   v += (1 - exp(-dt / tau)) * ((p - p_prev) / dt - v),
// which for a constant speed converges to exactly that speed and lags a
// changing one by about tau. Timestamps come from the device (the robot
// controller), not from arrival, so network jitter does not become velocity
// noise. A repeated timestamp (dt = 0) or an older one is ignored: no
// division by zero, no NaN. A gap longer than max_gap restarts the estimate
// from the plain difference over the gap (old velocity no longer applies).
#include <optional>

#include "ssm/core/base/geometry.hpp"

namespace ssm::core::inline cell {

struct VelocityFilterParams {
  double tau_s = 0.02;      // time constant; 0 = raw differences
  double max_gap_s = 0.5;   // a longer gap restarts the filter
};

class VelocityFilter {
 public:
  explicit VelocityFilter(VelocityFilterParams params = {}) : params_(params) {}

  enum class Update { kFirst, kFiltered, kRestarted, kIgnored };
  // Feeds the position at device time t_s; returns what it did with it.
  Update update(double t_s, Point2 p);

  Velocity2 velocity() const { return v_; }
  // False until two samples with increasing time have been seen.
  bool valid() const { return valid_; }
  void reset();

 private:
  VelocityFilterParams params_;
  std::optional<double> last_t_s_;
  Point2 last_p_;
  Velocity2 v_;
  bool valid_ = false;
};

}  // namespace ssm::core::cell
