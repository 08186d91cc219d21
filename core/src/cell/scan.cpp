#include "ssm/core/cell/scan.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace ssm::core::inline cell {

namespace {

// What of the scan's geometry differs from the scanner's, each part with the
// received and the configured value; empty when it matches.
std::string geometry_mismatch(const Scan& scan, const ScannerConfig& s) {
  std::ostringstream why;
  why << std::setprecision(10);
  const int expected = s.beam_count();
  if (static_cast<int>(scan.ranges_m.size()) != expected)
    why << scan.ranges_m.size() << " beams, configured " << expected;
  std::ostringstream angles;
  angles << std::setprecision(10);
  if (!std::isfinite(scan.angle_min_rad) || std::abs(scan.angle_min_rad - s.angle_min_rad()) > 1e-4)
    angles << "start angle (beam 0) " << rad_to_deg(scan.angle_min_rad) << " deg, configured "
           << rad_to_deg(s.angle_min_rad()) << " deg";
  if (!std::isfinite(scan.angle_increment_rad) || std::abs(scan.angle_increment_rad - s.resolution_rad) > 1e-6)
    angles << (angles.tellp() > 0 ? "; " : "") << "increment " << rad_to_deg(scan.angle_increment_rad)
           << " deg, configured " << rad_to_deg(s.resolution_rad) << " deg";
  if (angles.tellp() > 0) why << (why.tellp() > 0 ? "; " : "") << "angles differ: " << angles.str();
  return why.str();
}

}  // namespace

ScanCheck check_scan(const Scan& scan, const ScannerConfig& s, double absurd_factor) {
  if (const std::string g = geometry_mismatch(scan, s); !g.empty())
    return {false, "scanner '" + s.id + "': " + g};
  std::ostringstream why;
  const int expected = s.beam_count();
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
