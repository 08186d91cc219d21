#pragma once
// The gait of a tracked person (tracker/README.md, "Person tracks"): which of
// its legs stands on the floor and whether the person walks. A walker's feet
// alternate: one stands still on the floor while the other swings past it,
// so the mean of the two feet swings about the body centre within each step
// (by up to about 15 % of a step length), while the legs of a person standing
// or of a pushed mannequin keep their place about the centre. A foot that
// stands stays where it landed (a hidden one too), and a centre measured
// from the feet of a walker is less certain than one of a person standing.
// Pure: times are arguments.
#include <array>

#include "ssm/core/base/geometry.hpp"
#include "ssm/core/base/time.hpp"

namespace ssm::core::inline tracking {

struct GaitParams {
  double still_m = 0.03;          // a leg within this of where it landed stands (noise, a slow swing's end)
  double min_speed_m_s = 0.4;     // slower than this: no gait (standing, shuffling)
  double min_swing_s = 0.15;      // a foot that lifted off lands no sooner (a swing starts slowly)
  double gait_still_s = 0.12;     // a leg standing this long while the body moves: a walking gait ...
  double gait_memory_s = 0.5;     // ... for this long after
  double meas_var_m2 = 0.02;      // variance of a centre from a walker's feet ((14 cm)^2)
  double swing_speed_factor = 2.0;  // a hidden foot that lifted off swings at this x the body's speed
  double landing_ahead_m = 0.1;   // a swinging foot this far ahead of a moving body is landing
};

// One leg's gait record (its position and when it was last seen are kept
// beside it by the track, which moves them with its frame).
struct LegGait {
  TimeUs landed_us = 0;      // first seen standing in this stance (0: swinging or unknown)
  TimeUs still_us = 0;       // last seen standing
  TimeUs lifted_us = 0;      // last lift-off (0: none seen)
  bool ahead = false;        // last seen swinging landing_ahead_m ahead of a moving body: landing
};

struct GaitState {
  std::array<LegGait, 2> legs{};
  TimeUs walking_us = 0;     // last frame a leg stood for gait_still_s while the body moved (0: never)
};

// Leg k, last seen at `at` at `seen_us` (0: never), seen at p at stamp_us,
// the body predicted at `centre` with velocity `body`. Standing: within
// still_m of where it landed (or, just landed, of where it was last seen). A
// walker's foot lands ahead of the body and at least min_swing_s after it
// lifted off: a foot slow behind the body is lifting off, not landing. A
// landing is dated to the earlier sighting (the foot was already there).
// Updates at (a standing leg: where it landed; a swinging one: where it is
// seen) and seen_us.
void observe_leg(GaitState& g, int k, Point2& at, TimeUs& seen_us, Point2 p, TimeUs stamp_us, Point2 centre,
                 Velocity2 body, const GaitParams& params);

// Where leg k, last seen at `at` at `seen_us`, should be now: a standing leg
// stays, until the other foot lands after it (the feet alternate: it lifts
// off then and swings on at swing_speed_factor x the body's velocity, the
// mean speed of a swing in a symmetric gait). A swinging one last seen
// landing_ahead_m or more ahead of the body is landing there and stands from
// then on, by the same rule: a walker's foot swings that far ahead only to
// land, and moving it on with the body would feed the track's own speed back
// into the centre measured from it (the inner foot of a walker whom another
// walker hides). Any other swinging one moves on with the body.
Point2 predicted_leg(const GaitState& g, int k, Point2 at, TimeUs seen_us, Velocity2 body, TimeUs stamp_us,
                     const GaitParams& params);

// Does the person walk (a leg stood still while the body moved, within gait_memory_s)?
bool walking(const GaitState& g, TimeUs stamp_us, const GaitParams& params);

}  // namespace ssm::core::tracking
