#pragma once
// Foreground extraction: the echoes of a frame that are not background, as
// robot-frame points, grouped by scanner in beam order (what every clustering
// implementation starts from).
#include <vector>

#include "ssm/core/tracking/background.hpp"
#include "ssm/core/base/geometry.hpp"
#include "ssm/core/cell/scan.hpp"
#include "ssm/core/cell/scan_points.hpp"

namespace ssm::core::inline tracking {

struct ForegroundPoint {
  Point2 p;              // the echo, robot frame
  Point2 centre_guess;   // p pushed one leg radius away from the scanner: a leg's axis
  float range_m = 0.0f;
  int scanner = 0;       // index into the frame's scanners
  int beam = 0;
};

struct ForegroundFrame {
  std::vector<ForegroundPoint> points;   // scanner by scanner, beam order within each
  void clear() { points.clear(); }
};

// Appends the foreground of one scan (scan already checked against the projector's
// scanner). `scanner_index` is stored in each point.
void extract_foreground(const ScanProjector& proj, const ScannerBackground& bg,
                        const std::vector<float>& ranges_m, double tolerance_m,
                        double leg_radius_m, int scanner_index, ForegroundFrame& out);

}  // namespace ssm::core::tracking
