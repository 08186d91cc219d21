#pragma once
// `legs`: scan-order segmentation. Within one scanner's foreground, walking
// the beams in order, a component continues while neighbouring beams differ
// in range by at most jump_m (and at most max_gap_beams beams are skipped);
// anything else starts a new component. Linear in the number of beams.
#include "ssm/core/tracking/clustering.hpp"

namespace ssm::core::inline tracking {

void segment_scan_order(const ForegroundFrame& frame, const ClusterParams& params, Clusters& out);

class ScanOrderSegmenter final : public Clusterer {
 public:
  explicit ScanOrderSegmenter(const ClusterParams& p) : params_(p) {}
  std::string name() const override { return "legs"; }
  void cluster(const ForegroundFrame& frame, Clusters& out) override {
    segment_scan_order(frame, params_, out);
  }

 private:
  ClusterParams params_;
};

// A registry holding the implementations core provides ("legs").
ClustererRegistry core_clusterers();

}  // namespace ssm::core::tracking
