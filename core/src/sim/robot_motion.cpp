#include "ssm/core/sim/robot_motion.hpp"

#include <algorithm>
#include <cmath>

namespace ssm::core::inline sim {

namespace {
constexpr double kMaxStep_s = 0.001;
constexpr double kEps = 1e-12;

// Moves from speed v towards `target` at |a| for h seconds; returns distance, updates v.
double ramp(double& v, double target, double a, double h) {
  if (a <= 0.0 || std::abs(target - v) < kEps) {
    const double d = v * h;
    if (a <= 0.0) return d;
    v = target;
    return target * h;
  }
  const double sign = target > v ? 1.0 : -1.0;
  const double tau = std::abs(target - v) / a;
  if (tau >= h) {
    const double d = v * h + 0.5 * sign * a * h * h;
    v += sign * a * h;
    return d;
  }
  const double d = 0.5 * (v + target) * tau + target * (h - tau);
  v = target;
  return d;
}
}  // namespace

ShuttleMotion::ShuttleMotion(const ShuttleProgram& program, const RobotDynamics& dynamics, double t0_s)
    : program_(program), dyn_(dynamics), t_s_(t0_s), brake_start_s_(t0_s) {
  const Point2 d = program.to - program.from;
  length_m_ = norm(d);
  unit_ = length_m_ > 0 ? (1.0 / length_m_) * d : Point2{1.0, 0.0};
}

Point2 ShuttleMotion::tcp() const { return program_.from + s_ * unit_; }

Velocity2 ShuttleMotion::velocity() const {
  return {dir_ * v_ * unit_.x_m, dir_ * v_ * unit_.y_m};
}

double ShuttleMotion::override_value() const {
  if (mode_ == Mode::kStop) return 0.0;
  if (program_.speed_m_s <= 0.0) return 1.0;
  return std::min(1.0, cap_m_s_ / program_.speed_m_s);
}

MotionState ShuttleMotion::motion_state() const {
  if (mode_ == Mode::kStop) return MotionState::kPaused;
  return cap_m_s_ < program_.speed_m_s ? MotionState::kSlow : MotionState::kRunning;
}

void ShuttleMotion::advance_to(double t_s) {
  while (t_s - t_s_ > kEps) {
    double h = std::min(kMaxStep_s, t_s - t_s_);
    // Split at the end of the reaction time so that it is exact.
    if (mode_ == Mode::kStop && t_s_ < brake_start_s_ && t_s_ + h > brake_start_s_) h = brake_start_s_ - t_s_;
    step(h);
    t_s_ += h;
  }
}

void ShuttleMotion::step(double h) {
  const double remaining = dir_ > 0 ? length_m_ - s_ : s_;
  double d = 0.0;
  if (remaining <= kEps && v_ <= 1e-9) {
    // At an end: turn back (only while moving is allowed).
    s_ = dir_ > 0 ? length_m_ : 0.0;
    v_ = 0.0;
    if (mode_ == Mode::kMove && length_m_ > 0.0) dir_ = -dir_;
    return;
  }
  const double needed_decel = remaining > kEps ? v_ * v_ / (2.0 * remaining) : INFINITY;
  if (v_ > 0.0 && needed_decel >= dyn_.decel_m_s2) {
    // Brake so as to come to rest exactly at the end of the line.
    const double tau = v_ / needed_decel;
    if (tau <= h) {
      d = remaining;
      v_ = 0.0;
    } else {
      d = v_ * h - 0.5 * needed_decel * h * h;
      v_ -= needed_decel * h;
    }
  } else if (mode_ == Mode::kStop) {
    if (t_s_ + 1e-12 < brake_start_s_) d = v_ * h;  // reaction: speed held
    else d = ramp(v_, 0.0, dyn_.decel_m_s2, h);
  } else {
    const double target = cap_m_s_;
    d = ramp(v_, target, target > v_ ? dyn_.accel_m_s2 : dyn_.decel_m_s2, h);
  }
  d = std::clamp(d, 0.0, std::max(0.0, remaining));
  s_ += dir_ * d;
  s_ = std::clamp(s_, 0.0, length_m_);
  if (v_ < 0.0) v_ = 0.0;
}

void ShuttleMotion::stop(double t_s) {
  advance_to(t_s);
  if (mode_ == Mode::kStop) return;  // the stop already in force keeps its timing
  mode_ = Mode::kStop;
  brake_start_s_ = t_s_ + dyn_.reaction_s;
}

void ShuttleMotion::slow(double t_s, double limit_m_s) {
  advance_to(t_s);
  mode_ = Mode::kMove;
  cap_m_s_ = std::clamp(limit_m_s, 0.0, program_.speed_m_s);
}

void ShuttleMotion::resume(double t_s) {
  advance_to(t_s);
  mode_ = Mode::kMove;
  cap_m_s_ = program_.speed_m_s;
}

}  // namespace ssm::core::sim
