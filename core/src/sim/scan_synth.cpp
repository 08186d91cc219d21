#include "ssm/core/sim/scan_synth.hpp"

#include <algorithm>
#include <cmath>

#include "ssm/core/cell/scan_points.hpp"

namespace ssm::core::inline sim {

std::vector<float> synth_ranges(const ScannerConfig& scanner, const SynthScene& scene) {
  const ScanProjector proj(scanner);
  const Point2 o = proj.origin();
  std::vector<float> out(proj.beam_count(), 0.0f);
  for (int i = 0; i < proj.beam_count(); ++i) {
    const Point2 d = proj.direction(i);
    double best = INFINITY;
    for (const auto& c : scene.circles)
      if (const auto t = ray_circle(o, d, c)) best = std::min(best, *t);
    for (const auto& s : scene.segments)
      if (const auto t = ray_segment(o, d, s)) best = std::min(best, *t);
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

}  // namespace ssm::core::sim
