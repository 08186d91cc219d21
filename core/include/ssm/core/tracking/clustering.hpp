#pragma once
// The one interface tracker implementations differ in: foreground points ->
// clusters (index lists into the frame's points). Everything before (points,
// background) and after (legs, humans, tracks, occlusion) is shared code.
// Implementations register under a name in a ClustererRegistry value (no
// global registry: the process builds one and adds what it links).
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ssm/core/tracking/foreground.hpp"

namespace ssm::core::inline tracking {

struct ClusterParams {
  // legs (scan-order segmentation)
  double jump_m = 0.08;        // range jump between neighbouring beams that starts a component
  int max_gap_beams = 1;       // beams without foreground echo tolerated inside a component
  // pcl (Euclidean clustering of merged points)
  double cluster_tolerance_m = 0.06;
  int max_points = 1000;
};

using Clusters = std::vector<std::vector<int>>;

class Clusterer {
 public:
  virtual ~Clusterer() = default;
  virtual std::string name() const = 0;
  // Replaces `out` with the clusters of `frame`.
  virtual void cluster(const ForegroundFrame& frame, Clusters& out) = 0;
};

class ClustererRegistry {
 public:
  using Factory = std::function<std::unique_ptr<Clusterer>(const ClusterParams&)>;
  void add(std::string name, Factory factory);
  bool has(const std::string& name) const;
  // Throws std::invalid_argument naming the known implementations.
  std::unique_ptr<Clusterer> create(const std::string& name, const ClusterParams& params) const;
  std::vector<std::string> names() const;

 private:
  std::vector<std::pair<std::string, Factory>> entries_;
};

}  // namespace ssm::core::tracking
