#include "ssm/core/sim/human_motion.hpp"

#include <cmath>
#include <optional>
#include <numbers>

namespace ssm::core::inline sim {

namespace {

// Heading of the path segment [i, i+1], or nothing when it does not move.
std::optional<double> segment_heading(const std::vector<PathPoint>& p, std::size_t i) {
  const Point2 d = p[i + 1].position - p[i].position;
  if (norm(d) < 1e-9) return std::nullopt;
  return std::atan2(d.y_m, d.x_m);
}

}  // namespace

HumanState human_state_at(const HumanSpec& h, double t_s) {
  HumanState s;
  const auto& p = h.path;
  if (p.empty()) return s;
  // Segment index: the last point with t <= t_s (clamped to the path).
  std::size_t seg = 0;
  while (seg + 1 < p.size() && p[seg + 1].t_s <= t_s) ++seg;
  if (t_s <= p.front().t_s || p.size() == 1) {
    s.centre = p.front().position;
  } else if (seg + 1 >= p.size()) {
    s.centre = p.back().position;
  } else {
    const double dt = p[seg + 1].t_s - p[seg].t_s;
    const double f = (t_s - p[seg].t_s) / dt;
    s.centre = p[seg].position + f * (p[seg + 1].position - p[seg].position);
    s.velocity = {(p[seg + 1].position.x_m - p[seg].position.x_m) / dt,
                  (p[seg + 1].position.y_m - p[seg].position.y_m) / dt};
  }
  // Heading: the current segment's if it moves, else the last moving one before,
  // else the first moving one after.
  std::optional<double> heading;
  const std::size_t nseg = p.size() - 1;
  // Segments that have started by t_s (the current one included), newest first.
  std::size_t started = 0;
  if (t_s > p.front().t_s) started = seg + 1 >= p.size() ? nseg : seg + 1;
  for (std::size_t i = started; i-- > 0 && !heading;) heading = segment_heading(p, i);
  for (std::size_t i = 0; i < nseg && !heading; ++i) heading = segment_heading(p, i);
  s.heading_rad = heading.value_or(0.0);

  const Point2 fwd{std::cos(s.heading_rad), std::sin(s.heading_rad)};
  const Point2 left{-fwd.y_m, fwd.x_m};
  double swing_m = 0.0;
  if (h.kind == HumanKind::kWalker) {
    const double stride_m = kStridePerSpeed_s * speed(s.velocity);
    swing_m = 0.5 * stride_m * std::sin(2.0 * std::numbers::pi * t_s / kGaitPeriod_s);
  }
  const double half = 0.5 * h.leg_spacing_m;
  s.legs[0] = {s.centre + half * left + swing_m * fwd, h.leg_radius_m};
  s.legs[1] = {s.centre - half * left - swing_m * fwd, h.leg_radius_m};
  return s;
}

}  // namespace ssm::core::sim
