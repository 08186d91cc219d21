#pragma once
// Occluded regions as threats (SPEC section 7): a hidden region inside the
// protected area may hold a person. The monitor places an unseen person at
// the region's point nearest to each robot circle and evaluates S for it with
// the static human speed (nothing is measured about an unseen person) and
// C_H; the policy (ignore, slow, stop) says what a threat leads to:
//   ignore  no effect;
//   slow    the region takes part in choosing the slow cap like a person; when
//           no cap keeps S below D, STOP;
//   stop    any region with D < S forces STOP.
#include "ssm/core/geometry.hpp"
#include "ssm/core/monitor_config.hpp"
#include "ssm/core/separation_modes.hpp"

namespace ssm::core {

// Nearest point of the polygon (as a region) to p: p itself when inside.
Point2 closest_point(const Polygon& poly, Point2 p);

// Whether two simple polygons overlap (a vertex inside the other, or crossing edges).
bool polygons_overlap(const Polygon& a, const Polygon& b);

// A region matters when it is at least min_area and overlaps the protected
// area (every region counts when no protected area is configured).
bool region_relevant(const MonitorConfig& cfg, const Polygon& region);

// The unseen person standing at the edge of the region nearest to `robot_centre`.
HumanSample unseen_person(const Polygon& region, Point2 robot_centre, double age_s);

}  // namespace ssm::core
