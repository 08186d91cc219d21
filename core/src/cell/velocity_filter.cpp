#include "ssm/core/cell/velocity_filter.hpp"

#include <cmath>

namespace ssm::core::inline cell {

VelocityFilter::Update VelocityFilter::update(double t_s, Point2 p) {
  if (!std::isfinite(t_s) || !std::isfinite(p.x_m) || !std::isfinite(p.y_m)) return Update::kIgnored;
  if (!last_t_s_) {
    last_t_s_ = t_s;
    last_p_ = p;
    return Update::kFirst;
  }
  const double dt = t_s - *last_t_s_;
  if (!(dt > 0.0)) return Update::kIgnored;  // repeated or out of order
  const Velocity2 raw{(p.x_m - last_p_.x_m) / dt, (p.y_m - last_p_.y_m) / dt};
  last_t_s_ = t_s;
  last_p_ = p;
  if (!valid_ || dt > params_.max_gap_s) {
    const bool restart = valid_;
    v_ = raw;
    valid_ = true;
    return restart ? Update::kRestarted : Update::kFiltered;
  }
  const double alpha = params_.tau_s > 0.0 ? 1.0 - std::exp(-dt / params_.tau_s) : 1.0;
  v_.vx_m_s += alpha * (raw.vx_m_s - v_.vx_m_s);
  v_.vy_m_s += alpha * (raw.vy_m_s - v_.vy_m_s);
  return Update::kFiltered;
}

void VelocityFilter::reset() {
  last_t_s_.reset();
  v_ = {};
  valid_ = false;
}

}  // namespace ssm::core::cell
