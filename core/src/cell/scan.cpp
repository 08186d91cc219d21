#include "ssm/core/cell/scan.hpp"

#include <cmath>
#include <sstream>

namespace ssm::core::inline cell {

ScanCheck check_scan(const Scan& scan, const ScannerConfig& s, double absurd_factor) {
  std::ostringstream why;
  const int expected = s.beam_count();
  if (static_cast<int>(scan.ranges_m.size()) != expected) {
    why << "scanner '" << s.id << "': " << scan.ranges_m.size() << " beams, configured " << expected;
    return {false, why.str()};
  }
  if (!std::isfinite(scan.angle_min_rad) || std::abs(scan.angle_min_rad - s.angle_min_rad()) > 1e-4 ||
      !std::isfinite(scan.angle_increment_rad) ||
      std::abs(scan.angle_increment_rad - s.resolution_rad) > 1e-6) {
    why << "scanner '" << s.id << "': angles (min " << scan.angle_min_rad << ", increment "
        << scan.angle_increment_rad << " rad) differ from the configured (" << s.angle_min_rad()
        << ", " << s.resolution_rad << ")";
    return {false, why.str()};
  }
  int nan = 0, neg = 0, absurd = 0, first = -1;
  const double limit = absurd_factor * s.range_max_m;
  for (int i = 0; i < expected; ++i) {
    const float r = scan.ranges_m[i];
    bool bad = true;
    if (!std::isfinite(r)) ++nan;
    else if (r < 0.0f) ++neg;
    else if (r > limit) ++absurd;
    else bad = false;
    if (bad && first < 0) first = i;
  }
  if (nan + neg + absurd == 0) return {};
  why << "scanner '" << s.id << "': bad ranges (" << nan << " NaN/inf, " << neg << " negative, "
      << absurd << " above " << limit << " m; first at beam " << first << ")";
  return {false, why.str()};
}

}  // namespace ssm::core::cell
