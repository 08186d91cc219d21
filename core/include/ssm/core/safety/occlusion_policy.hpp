#pragma once
// Occluded regions as threats (docs/DESIGN.md#occlusion-policy): a hidden region inside the
// protected area may hold a person. The monitor places an unseen person at
// the region's point nearest to each robot circle and evaluates S for it with
// the static human speed (nothing is measured about an unseen person) and
// C_H; the policy (ignore, slow, stop) says what a threat leads to:
//   ignore  no effect;
//   slow    the region takes part in choosing the slow cap like a person; when
//           no cap keeps S below D, STOP;
//   stop    any region with D < S forces STOP.
#include <optional>

#include "ssm/core/base/geometry.hpp"
#include "ssm/core/safety/monitor_config.hpp"
#include "ssm/core/safety/separation_modes.hpp"

namespace ssm::core::inline safety {

// Nearest point of the polygon (as a region) to p: p itself when inside.
Point2 closest_point(const Polygon& poly, Point2 p);

// A convex polygon (either orientation, no three vertices needed in a row).
bool is_convex(const Polygon& poly);

// The part of `subject` inside the convex polygon `convex` (Sutherland-Hodgman,
// counter-clockwise). For a non-convex subject the result may carry zero-width
// edges along the clip boundary: its area is exact and a nearest point on it is
// never farther than the true one, so it errs on the safe side.
Polygon clip_to_convex(const Polygon& subject, const Polygon& convex);

// The part of a region that matters: the region clipped to the protected area
// (the whole region when none is configured) when that part is at least
// min_area, else nothing.
std::optional<Polygon> relevant_part(const MonitorConfig& cfg, const Polygon& region);

// The unseen person standing at the edge of the region nearest to `robot_centre`.
HumanSample unseen_person(const Polygon& region, Point2 robot_centre, double age_s);

}  // namespace ssm::core::safety
