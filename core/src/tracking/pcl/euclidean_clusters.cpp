#include "ssm/core/tracking/pcl/euclidean_clusters.hpp"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>

#include <algorithm>

namespace ssm::core::inline tracking {

std::vector<std::vector<int>> euclidean_clusters(const std::vector<Point2>& points, double tolerance_m,
                                                 int min_size, int max_size) {
  std::vector<std::vector<int>> out;
  if (points.empty()) return out;
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->reserve(points.size());
  for (const auto& p : points)
    cloud->push_back(pcl::PointXYZ(static_cast<float>(p.x_m), static_cast<float>(p.y_m), 0.0f));
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
  tree->setInputCloud(cloud);
  std::vector<pcl::PointIndices> clusters;
  pcl::EuclideanClusterExtraction<pcl::PointXYZ> ec;
  ec.setClusterTolerance(tolerance_m);
  ec.setMinClusterSize(std::max(1, min_size));
  ec.setMaxClusterSize(std::max(1, max_size));
  ec.setSearchMethod(tree);
  ec.setInputCloud(cloud);
  ec.extract(clusters);
  for (const auto& c : clusters) {
    std::vector<int> idx(c.indices.begin(), c.indices.end());
    std::sort(idx.begin(), idx.end());
    out.push_back(std::move(idx));
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.front() < b.front(); });
  return out;
}

void PclClusterer::cluster(const ForegroundFrame& frame, Clusters& out) {
  pts_.clear();
  for (const auto& p : frame.points) pts_.push_back(p.p);
  // Size limits are applied by the shared leg step; here every cluster counts.
  out = euclidean_clusters(pts_, params_.cluster_tolerance_m, 1, params_.max_points);
}

void add_pcl_clusterers(ClustererRegistry& registry) {
  registry.add("pcl", [](const ClusterParams& p) { return std::make_unique<PclClusterer>(p); });
}

}  // namespace ssm::core::tracking
