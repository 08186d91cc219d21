#include "ssm/core/safety/occlusion_policy.hpp"

#include <algorithm>
#include <cmath>

namespace ssm::core::inline safety {

namespace {
Point2 closest_on_segment(Point2 p, Point2 a, Point2 b) {
  const Point2 d = b - a;
  const double len2 = dot(d, d);
  if (len2 <= 0.0) return a;
  double t = dot(p - a, d) / len2;
  t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
  return a + t * d;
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

bool is_convex(const Polygon& poly) {
  const std::size_t n = poly.size();
  if (n < 3) return false;
  int sign = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double c = cross(poly[(i + 1) % n] - poly[i], poly[(i + 2) % n] - poly[(i + 1) % n]);
    if (std::abs(c) < 1e-12) continue;
    const int s = c > 0 ? 1 : -1;
    if (sign != 0 && s != sign) return false;
    sign = s;
  }
  return sign != 0;
}

Polygon clip_to_convex(const Polygon& subject, const Polygon& convex) {
  Polygon clip = convex;
  if (signed_area(clip) < 0) std::reverse(clip.begin(), clip.end());
  Polygon out = subject;
  if (signed_area(out) < 0) std::reverse(out.begin(), out.end());
  for (std::size_t i = 0, n = clip.size(); i < n && !out.empty(); ++i) {
    const Point2 a = clip[i], b = clip[(i + 1) % n];
    const auto inside = [&](Point2 p) { return cross(b - a, p - a) >= 0.0; };
    const Polygon in = std::move(out);
    out.clear();
    for (std::size_t j = 0, m = in.size(); j < m; ++j) {
      const Point2 p = in[j], q = in[(j + 1) % m];
      const bool p_in = inside(p), q_in = inside(q);
      if (p_in) out.push_back(p);
      if (p_in != q_in) {
        // Where pq crosses the clip line ab.
        const double t = cross(b - a, a - p) / cross(b - a, q - p);
        out.push_back(p + t * (q - p));
      }
    }
  }
  return out;
}

std::optional<Polygon> relevant_part(const MonitorConfig& cfg, const Polygon& region) {
  Polygon part = cfg.protected_area.empty() ? region : clip_to_convex(region, cfg.protected_area);
  if (part.size() < 3 || std::abs(signed_area(part)) < cfg.occlusion_min_area_m2) return std::nullopt;
  return part;
}

HumanSample unseen_person(const Polygon& region, Point2 robot_centre, double age_s) {
  HumanSample h;
  h.position = closest_point(region, robot_centre);
  h.unseen = true;
  h.age_s = age_s;
  return h;
}

}  // namespace ssm::core::safety
