#include "ssm/core/tracking/leg_segmentation.hpp"

#include <cmath>

namespace ssm::core::inline tracking {

void segment_scan_order(const ForegroundFrame& frame, const ClusterParams& params, Clusters& out) {
  out.clear();
  const auto& pts = frame.points;
  for (int i = 0; i < static_cast<int>(pts.size()); ++i) {
    const ForegroundPoint& p = pts[i];
    bool starts = out.empty() || i == 0;
    if (!starts) {
      const ForegroundPoint& q = pts[i - 1];
      starts = q.scanner != p.scanner || p.beam - q.beam > params.max_gap_beams + 1 ||
               std::abs(p.range_m - q.range_m) > params.jump_m;
    }
    if (starts) out.emplace_back();
    out.back().push_back(i);
  }
}

ClustererRegistry core_clusterers() {
  ClustererRegistry r;
  r.add("legs", [](const ClusterParams& p) { return std::make_unique<ScanOrderSegmenter>(p); });
  return r;
}

}  // namespace ssm::core::tracking
