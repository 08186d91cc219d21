#include "ssm/core/tracking/foreground.hpp"

namespace ssm::core::inline tracking {

void extract_foreground(const ScanProjector& proj, const ScannerBackground& bg,
                        const std::vector<float>& ranges_m, double tolerance_m,
                        double leg_radius_m, int scanner_index, ForegroundFrame& out) {
  const ScannerConfig& s = proj.scanner();
  const int n = proj.beam_count();
  for (int i = 0; i < n; ++i) {
    const float r = ranges_m[i];
    if (!is_foreground(r, bg.ranges_m[i], tolerance_m, s)) continue;
    ForegroundPoint fp;
    fp.p = proj.point(i, r);
    fp.centre_guess = proj.point(i, r + leg_radius_m);
    fp.range_m = r;
    fp.scanner = scanner_index;
    fp.beam = i;
    out.points.push_back(fp);
  }
}

}  // namespace ssm::core::tracking
