#include "ssm/core/safety/slow_resume.hpp"

namespace ssm::core::inline safety {

ReleaseResult apply_release_hold(const ReleaseState& prev, const SpeedDecision& target,
                                 TimeUs now_us, DurationUs hold_us) {
  ReleaseResult r;
  r.next = prev;
  if (allowed_speed(target) <= allowed_speed(prev.in_force)) {
    // Same or more restrictive: at once, and any pending release is cancelled.
    r.next.in_force = target;
    r.next.pending = false;
    return r;
  }
  if (!prev.pending) {
    r.next.pending = true;
    r.next.pending_since_us = now_us;
    r.next.pending_target = target;
  } else {
    r.next.pending_target = more_restrictive(prev.pending_target, target);
  }
  const DurationUs waited = now_us - r.next.pending_since_us;
  if (waited >= hold_us) {
    r.next.in_force = r.next.pending_target;
    r.next.pending = false;
    return r;
  }
  r.holding = true;
  r.hold_remaining_s = us_to_s(hold_us - waited);
  return r;
}

}  // namespace ssm::core::safety
