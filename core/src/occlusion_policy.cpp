#include "ssm/core/occlusion_policy.hpp"

#include <cmath>

namespace ssm::core {

namespace {
Point2 closest_on_segment(Point2 p, Point2 a, Point2 b) {
  const Point2 d = b - a;
  const double len2 = dot(d, d);
  if (len2 <= 0.0) return a;
  double t = dot(p - a, d) / len2;
  t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
  return a + t * d;
}

bool segments_cross(Point2 a, Point2 b, Point2 c, Point2 d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}
}  // namespace

Point2 closest_point(const Polygon& poly, Point2 p) {
  if (contains(poly, p)) return p;
  Point2 best = poly.empty() ? p : poly.front();
  double best_d = INFINITY;
  for (std::size_t i = 0, n = poly.size(); i < n; ++i) {
    const Point2 q = closest_on_segment(p, poly[i], poly[(i + 1) % n]);
    const double d = distance(p, q);
    if (d < best_d) best_d = d, best = q;
  }
  return best;
}

bool polygons_overlap(const Polygon& a, const Polygon& b) {
  for (const auto& p : a)
    if (contains(b, p)) return true;
  for (const auto& p : b)
    if (contains(a, p)) return true;
  for (std::size_t i = 0, n = a.size(); i < n; ++i)
    for (std::size_t j = 0, m = b.size(); j < m; ++j)
      if (segments_cross(a[i], a[(i + 1) % n], b[j], b[(j + 1) % m])) return true;
  return false;
}

bool region_relevant(const MonitorConfig& cfg, const Polygon& region) {
  if (std::abs(signed_area(region)) < cfg.occlusion_min_area_m2) return false;
  return cfg.protected_area.empty() || polygons_overlap(region, cfg.protected_area);
}

HumanSample unseen_person(const Polygon& region, Point2 robot_centre, double age_s) {
  HumanSample h;
  h.position = closest_point(region, robot_centre);
  h.unseen = true;
  h.age_s = age_s;
  return h;
}

}  // namespace ssm::core
