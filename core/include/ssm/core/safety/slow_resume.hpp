#pragma once
// Release logic: a more restrictive decision takes effect at once; a less
// restrictive one (RESUME after STOP, a higher slow cap) only after it has been
// wanted continuously for the hold time. The hysteresis margin is applied by
// the caller when it evaluates a release (D - S >= margin); this file keeps the
// timing. Restrictiveness is the allowed speed: STOP 0 < SLOW cap < RUN.
#include <limits>

#include "ssm/core/safety/command_auth.hpp"
#include "ssm/core/base/time.hpp"

namespace ssm::core::inline safety {

struct SpeedDecision {
  CommandOp op = CommandOp::kStop;
  double limit_m_s = 0.0;  // SLOW: the cap; STOP: 0; RUN: unused
  friend bool operator==(const SpeedDecision&, const SpeedDecision&) = default;
};

// Allowed speed of a decision: 0 for STOP, the cap for SLOW, infinity for RUN.
inline double allowed_speed(const SpeedDecision& d) {
  switch (d.op) {
    case CommandOp::kStop: return 0.0;
    case CommandOp::kSlow: return d.limit_m_s;
    case CommandOp::kResume: return std::numeric_limits<double>::infinity();
  }
  return 0.0;
}
inline SpeedDecision more_restrictive(const SpeedDecision& a, const SpeedDecision& b) {
  return allowed_speed(b) < allowed_speed(a) ? b : a;
}

struct ReleaseState {
  SpeedDecision in_force;      // starts as STOP
  bool pending = false;        // a release is waiting for the hold time
  TimeUs pending_since_us = 0;
  SpeedDecision pending_target;  // the most restrictive target seen while pending
};

struct ReleaseResult {
  ReleaseState next;
  bool holding = false;          // a release is pending: in_force is kept
  double hold_remaining_s = 0.0;
};

ReleaseResult apply_release_hold(const ReleaseState& prev, const SpeedDecision& target,
                                 TimeUs now_us, DurationUs hold_us);

}  // namespace ssm::core::safety
