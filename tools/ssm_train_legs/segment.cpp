#include "segment.hpp"

#include <cmath>

namespace ssm::tools::train_legs {

core::Point2 Cluster::centroid() const {
  core::Point2 sum{0, 0};
  for (const auto& p : points) sum = sum + p;
  return points.empty() ? sum : (1.0 / static_cast<double>(points.size())) * sum;
}

bool is_echo(const ScanGeometry& g, float range_m) {
  return std::isfinite(range_m) && range_m > g.range_min_m && range_m < g.range_max_m;
}

std::vector<Cluster> segment_scan(const ScanGeometry& g, std::span<const float> ranges_m, const SegmentParams& p) {
  std::vector<Cluster> out;
  Cluster cur;
  const auto close = [&] {
    if (cur.points.empty()) return;
    const bool enough = static_cast<int>(cur.points.size()) >= p.min_points;
    const bool narrow = core::distance(cur.points.front(), cur.points.back()) <= p.max_width_m;
    if (enough && narrow) out.push_back(std::move(cur));
    cur = {};
  };
  for (std::size_t i = 0; i < ranges_m.size(); ++i) {
    const float r = ranges_m[i];
    if (!is_echo(g, r)) continue;
    const double a = g.angle_min_rad + static_cast<double>(i) * g.angle_increment_rad;
    const core::Point2 pt{r * std::cos(a), r * std::sin(a)};
    if (!cur.points.empty() && core::distance(cur.points.back(), pt) > p.jump_m) close();
    if (cur.points.empty()) cur.first_beam = static_cast<int>(i);
    cur.last_beam = static_cast<int>(i);
    cur.points.push_back(pt);
  }
  close();
  return out;
}

std::vector<std::size_t> clusters_near(std::span<const Cluster> clusters, std::span<const core::Point2> positions,
                                       double match_m) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < clusters.size(); ++i) {
    const auto c = clusters[i].centroid();
    for (const auto& q : positions)
      if (core::distance(c, q) <= match_m) {
        out.push_back(i);
        break;
      }
  }
  return out;
}

}  // namespace ssm::tools::train_legs
