#pragma once
// The simulated robot controller's motion: a TCP shuttling on a straight line
// between two points with a trapezoidal speed profile, obeying STOP / SLOW /
// RESUME as SSM assumes (robot_bridge/README.md, docs/DESIGN.md#simulator-and-trial-protocol). Pure: time is an argument.
//
// - Starts stopped at `from`, until the first slow() or resume().
// - stop(t): the speed is held for reaction_s, then the TCP decelerates at
//   decel_m_s2 to rest, so it travels v*reaction_s + v^2/(2*decel_m_s2).
// - slow(t, limit): speed cap min(programmed, limit) (override = min(1, limit/speed)).
// - resume(t): accelerate (accel_m_s2) back to the programmed speed.
// - At each end of the line it brakes at decel_m_s2 so as to come to rest
//   exactly there, then turns back.
#include "ssm/core/base/geometry.hpp"

namespace ssm::core::inline sim {

struct ShuttleProgram {
  Point2 from;
  Point2 to;
  double speed_m_s = 0.0;
};

struct RobotDynamics {
  double reaction_s = 0.0;
  double decel_m_s2 = 0.0;
  double accel_m_s2 = 0.0;
};

enum class MotionState { kRunning, kSlow, kPaused };  // as robot_state_t.MOTION_*

class ShuttleMotion {
 public:
  ShuttleMotion(const ShuttleProgram& program, const RobotDynamics& dynamics, double t0_s);

  // Integrates the motion up to t_s (earlier times are ignored).
  void advance_to(double t_s);
  // Commands take effect at t_s (the motion is advanced there first).
  void stop(double t_s);
  void slow(double t_s, double limit_m_s);
  void resume(double t_s);

  double time_s() const { return t_s_; }
  Point2 tcp() const;
  Velocity2 velocity() const;
  double speed_m_s() const { return v_; }
  double programmed_speed_m_s() const { return program_.speed_m_s; }
  double override_value() const;
  MotionState motion_state() const;
  bool stop_in_force() const { return mode_ == Mode::kStop; }
  // Distance travelled from `from` along the line, m.
  double position_m() const { return s_; }
  int direction() const { return dir_; }

 private:
  enum class Mode { kMove, kStop };
  void step(double h);

  ShuttleProgram program_;
  RobotDynamics dyn_;
  Point2 unit_;
  double length_m_ = 0.0;
  double t_s_ = 0.0;
  double s_ = 0.0;   // along the line from `from`
  double v_ = 0.0;   // speed, >= 0
  int dir_ = 1;      // +1 towards `to`
  Mode mode_ = Mode::kStop;
  double cap_m_s_ = 0.0;
  double brake_start_s_ = 0.0;  // when the braking of a stop begins (end of reaction)
};

}  // namespace ssm::core::sim
