#include "ssm/core/tracking/gait.hpp"

#include <algorithm>

namespace ssm::core::inline tracking {

void observe_leg(GaitState& g, int k, Point2& at, TimeUs& seen_us, Point2 p, TimeUs stamp_us, Point2 centre,
                 Velocity2 body, const GaitParams& params) {
  LegGait& l = g.legs[k];
  const bool was_still = l.landed_us != 0;
  const bool moving_body = speed(body) >= params.min_speed_m_s;
  bool still = seen_us != 0 && distance(p, at) <= params.still_m;
  if (still && !was_still) {
    const Point2 d = p - centre;
    const bool behind = moving_body && d.x_m * body.vx_m_s + d.y_m * body.vy_m_s < 0.0;
    const bool too_soon = l.lifted_us != 0 && us_to_s(stamp_us - l.lifted_us) < params.min_swing_s;
    still = !behind && !too_soon;
  }
  if (still) {
    if (!was_still) {
      // It stood here already when last seen.
      l.landed_us = seen_us;
      at = p;
    }
    l.still_us = stamp_us;
    if (moving_body && us_to_s(l.still_us - l.landed_us) >= params.gait_still_s) g.walking_us = stamp_us;
  } else {
    if (was_still) l.lifted_us = stamp_us;
    l.landed_us = 0;
    at = p;
  }
  // Ahead along the walking direction (a pushed mannequin's legs are beside
  // its centre, never this far ahead).
  const Point2 d = at - centre;
  l.ahead = !still && moving_body &&
            d.x_m * body.vx_m_s + d.y_m * body.vy_m_s >= params.landing_ahead_m * speed(body);
  seen_us = stamp_us;
}

Point2 predicted_leg(const GaitState& g, int k, Point2 at, TimeUs seen_us, Velocity2 body, TimeUs stamp_us,
                     const GaitParams& params) {
  if (seen_us == 0) return at;
  const LegGait& l = g.legs[k];
  const LegGait& other = g.legs[1 - k];
  double dt = us_to_s(stamp_us - seen_us);
  const TimeUs landed_us = l.landed_us != 0 ? l.landed_us : (l.ahead ? seen_us : TimeUs{0});
  if (landed_us != 0) {
    if (other.landed_us <= landed_us) return at;   // standing
    // The other foot landed after this one: this one lifted off then.
    dt = params.swing_speed_factor * us_to_s(stamp_us - std::max(seen_us, other.landed_us));
  }
  return at + Point2{body.vx_m_s * dt, body.vy_m_s * dt};
}

bool walking(const GaitState& g, TimeUs stamp_us, const GaitParams& params) {
  return g.walking_us != 0 && us_to_s(stamp_us - g.walking_us) <= params.gait_memory_s;
}

}  // namespace ssm::core::tracking
