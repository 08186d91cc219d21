#pragma once
// `pcl`: PCL EuclideanClusterExtraction over the merged foreground points of
// all scanners (a kd-tree; points closer than the tolerance join a cluster).
#include <vector>

#include "ssm/core/tracking/clustering.hpp"
#include "ssm/core/base/geometry.hpp"

namespace ssm::core::inline tracking {

// Clusters as index lists into `points`, each sorted ascending, clusters
// ordered by their smallest index (deterministic).
std::vector<std::vector<int>> euclidean_clusters(const std::vector<Point2>& points, double tolerance_m,
                                                 int min_size, int max_size);

class PclClusterer final : public Clusterer {
 public:
  explicit PclClusterer(const ClusterParams& p) : params_(p) {}
  std::string name() const override { return "pcl"; }
  void cluster(const ForegroundFrame& frame, Clusters& out) override;

 private:
  ClusterParams params_;
  std::vector<Point2> pts_;
};

void add_pcl_clusterers(ClustererRegistry& registry);

}  // namespace ssm::core::tracking
