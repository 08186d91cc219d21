#pragma once
// The monitor's decision as a pure function (docs/DESIGN.md#separation-monitoring):
//   (config, tracks, robot circles, occlusion map, now, previous state)
//     -> (command in force, every pair explained, next state)
//
// 1. Fail-safe (monitor_failsafe.hpp): any doubt -> STOP with the reason.
// 2. For every object x robot circle (and, unless the occlusion policy is
//    `ignore`, every relevant occluded region x robot circle) S is evaluated at
//    the speed the robot would be allowed under each candidate decision
//    (separation_modes.hpp): RESUME at the programmed speed, else the largest
//    slow cap (closed form, then the configured list and minimum) with D >= S
//    for every pair, else STOP. A release (any candidate above the limit in
//    force) needs D - S >= hysteresis for every pair.
// 3. Degraded tracker: STOP when it becomes degraded (a scanner just lost),
//    then extra margin in C and a speed cap; danger-index policy:
//    the largest DI-safe speed as a cap. The most restrictive result wins.
// 4. Releases wait for the hold time (slow_resume.hpp).
#include <cstdint>
#include <string>
#include <vector>

#include "ssm/core/safety/danger_index.hpp"
#include "ssm/core/safety/monitor_config.hpp"
#include "ssm/core/safety/monitor_failsafe.hpp"
#include "ssm/core/safety/monitor_inputs.hpp"
#include "ssm/core/safety/separation.hpp"
#include "ssm/core/safety/separation_modes.hpp"
#include "ssm/core/safety/slow_resume.hpp"

namespace ssm::core::inline safety {

struct PairReport {
  std::int32_t object_id = 0;   // track id, or -1 - index for an occluded region
  std::string robot_circle;
  bool occluded = false;
  double distance_m = 0.0;      // D
  SeparationTerms terms;        // S at the speed the robot would run (or resume) at
  double uncertainty_m = 0.0;   // part of S from covariance, data age, degraded margin
  double closing_speed_m_s = 0.0;
  double time_to_contact_s = -1.0;
  double margin_m = 0.0;        // D - S
  double max_speed_m_s = 0.0;   // closed-form largest robot speed with S <= D
  bool has_danger = false;
  DangerIndices danger;         // at the pair's K_R and D (when enabled)
  PairBasis basis;              // speed-independent parts, for re-evaluation at other caps
};

struct Decision {
  SpeedDecision command;        // in force (after the hold)
  SpeedDecision target;         // what the inputs call for now
  std::string reason;
  std::int32_t object_id = -1;  // of the decisive pair, -1 if none
  std::string robot_circle;
  int decisive_pair = -1;       // index into pairs
  double min_margin_m = 0.0;    // min over pairs of D - S (infinity without pairs)
  bool failsafe = false;        // stopped by a fail-safe reason
  bool holding = false;         // a release waits for the hold time
  double hold_remaining_s = 0.0;
  double programmed_speed_m_s = 0.0;
  InputAges ages;
  std::vector<PairReport> pairs;
};

// What the monitor carries from one decision to the next.
struct MonitorState {
  ReleaseState release;  // the command in force and any pending release (starts as STOP)
  // The tracker was DEGRADED at the last decision: the first decision that
  // sees it DEGRADED stops, the degraded release follows after the hold.
  bool tracker_was_degraded = false;
};

// `out` is overwritten (its buffers reused); returns the next state.
MonitorState decide(const MonitorConfig& cfg, const MonitorInputs& in, TimeUs now_us,
                    const MonitorState& prev, Decision& out);

}  // namespace ssm::core::safety
