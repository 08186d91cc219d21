#include "ssm/core/scan_synth.hpp"

#include <cmath>

#include "ssm/core/scan_points.hpp"

namespace ssm::core {

double ray_circle(Point2 o, Point2 d, const Circle& c) {
  const Point2 oc = o - c.centre;
  const double b = dot(oc, d);
  const double cc = dot(oc, oc) - c.radius_m * c.radius_m;
  const double disc = b * b - cc;
  if (disc < 0.0) return INFINITY;
  const double s = std::sqrt(disc);
  const double t0 = -b - s, t1 = -b + s;
  if (t0 > 1e-9) return t0;
  if (t1 > 1e-9) return INFINITY;   // inside the circle: no echo from the inside
  return INFINITY;
}

double ray_segment(Point2 o, Point2 d, const Segment& s) {
  const Point2 e = s.b - s.a;
  const double den = cross(d, e);
  if (std::abs(den) < 1e-12) return INFINITY;
  const Point2 ao = s.a - o;
  const double t = cross(ao, e) / den;
  const double u = cross(ao, d) / den;
  if (t > 1e-9 && u >= 0.0 && u <= 1.0) return t;
  return INFINITY;
}

std::vector<float> synth_ranges(const ScannerConfig& scanner, const SynthScene& scene) {
  const ScanProjector proj(scanner);
  const Point2 o = proj.origin();
  std::vector<float> out(proj.beam_count(), 0.0f);
  for (int i = 0; i < proj.beam_count(); ++i) {
    const Point2 d = proj.direction(i);
    double best = INFINITY;
    for (const auto& c : scene.circles) best = std::min(best, ray_circle(o, d, c));
    for (const auto& s : scene.segments) best = std::min(best, ray_segment(o, d, s));
    if (best >= scanner.range_min_m && best <= scanner.range_max_m) out[i] = static_cast<float>(best);
  }
  return out;
}

Scan synth_scan(const ScannerConfig& scanner, const SynthScene& scene, TimeUs stamp_us) {
  return {scanner.id, stamp_us, scanner.angle_min_rad(), scanner.resolution_rad,
          synth_ranges(scanner, scene)};
}

SynthScene cell_scene(const CellConfig& cell) { return {cell.circles, cell.segments}; }

void add_person(SynthScene& scene, Point2 centre, double heading_rad, double half_sep_m, double leg_r_m) {
  const Point2 across{-std::sin(heading_rad), std::cos(heading_rad)};
  scene.circles.push_back({centre + half_sep_m * across, leg_r_m});
  scene.circles.push_back({centre - half_sep_m * across, leg_r_m});
}

}  // namespace ssm::core
