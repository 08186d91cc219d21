#include "ssm/core/cell/scan_points.hpp"

#include <cmath>

namespace ssm::core::inline cell {

ScanProjector::ScanProjector(const ScannerConfig& scanner) : scanner_(scanner) {
  const int n = scanner.beam_count();
  cos_.resize(n);
  sin_.resize(n);
  for (int i = 0; i < n; ++i) {
    const double a = scanner.pose.yaw_rad + scanner.bearing_rad(i);
    cos_[i] = std::cos(a);
    sin_[i] = std::sin(a);
  }
}

int ScanProjector::beam_towards(Point2 p) const {
  const Point2 local = inverse_transform(scanner_.pose, p);
  const double bearing = std::atan2(local.y_m, local.x_m);
  // Bearings are measured from angle_min, wrapping for FOVs near 360 deg.
  double rel = bearing - scanner_.angle_min_rad();
  const double two_pi = 2.0 * std::numbers::pi;
  rel = std::fmod(rel, two_pi);
  if (rel < 0) rel += two_pi;
  // Strictly inside the FOV: the first and last beams bound what the scanner sees.
  if (rel > scanner_.fov_rad + 1e-9) return -1;
  const long idx = std::min<long>(std::lround(rel / scanner_.resolution_rad), beam_count() - 1);
  return static_cast<int>(idx);
}

std::vector<Point2> scan_to_points(const ScanProjector& proj, const std::vector<float>& ranges_m) {
  std::vector<Point2> out;
  const int n = std::min<int>(proj.beam_count(), static_cast<int>(ranges_m.size()));
  out.reserve(n);
  for (int i = 0; i < n; ++i)
    if (is_echo(ranges_m[i], proj.scanner())) out.push_back(proj.point(i, ranges_m[i]));
  return out;
}

}  // namespace ssm::core::cell
