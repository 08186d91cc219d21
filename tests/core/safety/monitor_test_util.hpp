#pragma once
// Shared fixtures for the monitor's core tests: the worked-example config
// (static, T_R 0.41, A 5, C_H 0.5 + C_R 0.4 = 0.9, K_H 2) and input builders.
#include <limits>

#include "ssm/core/safety/monitor_decision.hpp"

namespace ssm::core::testing {

inline constexpr TimeUs kT0 = 1'700'000'000'000'000;

inline MonitorConfig worked_example_config() {
  MonitorConfig c;
  c.mode = SeparationMode::kStatic;
  c.t_r_s = 0.41;
  c.a_m_s2 = 5.0;
  c.c_h_m = 0.5;
  c.c_r_m = 0.4;
  c.k_h_static_m_s = 2.0;
  c.k_sigma = 2.0;
  c.hysteresis_m = 0.2;
  c.hold_time_s = 1.0;
  c.max_future_skew_s = 0.05;
  c.tracks_timeout_s = 0.3;
  c.robot_timeout_s = 0.2;
  c.occlusion_timeout_s = 0.5;
  c.slow_enabled = true;
  c.slow_caps_m_s = {0.25, 0.1};
  c.slow_min_cap_m_s = 0.1;
  c.degraded_extra_margin_m = 0.3;
  c.degraded_max_speed_m_s = 0.25;
  c.occlusion_policy = OcclusionPolicy::kIgnore;
  c.occlusion_min_area_m2 = 0.05;
  return c;
}

// A human standing still at (x, 0), radius 0.2, no covariance.
inline TrackInput person(int id, double x_m, double y_m = 0.0) {
  TrackInput t;
  t.id = id;
  t.position = {x_m, y_m};
  t.radius_m = 0.2;
  return t;
}

// The robot: one stationary circle "tool" at the origin, programmed at 0.5 m/s.
inline RobotInput robot_at_origin(TimeUs utime, double programmed_m_s = 0.5) {
  RobotInput r;
  r.utime = utime;
  r.commanded_speed_m_s = programmed_m_s;
  r.circles.push_back({"tool", {0.0, 0.0}, {0.0, 0.0}, 0.1});
  return r;
}

// Holds the inputs and the state between calls; every step stamps fresh inputs.
struct Harness {
  MonitorConfig cfg = worked_example_config();
  TracksInput tracks;
  RobotInput robot = robot_at_origin(kT0);
  OcclusionInput occlusion;
  MonitorState state;
  Decision out;
  TimeUs now = kT0;
  std::vector<std::string> channel_faults;  // rogue traffic / clock skew found by the process

  const Decision& step(TimeUs at, bool refresh = true) {
    now = at;
    if (refresh) tracks.utime = robot.utime = occlusion.utime = at;
    MonitorInputs in{&tracks, &robot, &occlusion, channel_faults};
    state = decide(cfg, in, now, state, out);
    return out;
  }
  // Reaches RUN: clear for the hold time.
  void run_clear() {
    tracks.tracks.clear();
    step(now);
    step(now + s_to_us(cfg.hold_time_s));
  }
};

}  // namespace ssm::core::testing
