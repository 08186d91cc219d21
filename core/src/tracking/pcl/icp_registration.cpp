#include "ssm/core/tracking/pcl/icp_registration.hpp"

#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/icp.h>
#include <pcl/registration/transformation_estimation_2D.h>

#include <cmath>
#include <sstream>

namespace ssm::core::inline tracking {

namespace {
pcl::PointCloud<pcl::PointXYZ>::Ptr to_cloud(const std::vector<Point2>& pts) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr c(new pcl::PointCloud<pcl::PointXYZ>);
  for (const auto& p : pts) c->push_back(pcl::PointXYZ(static_cast<float>(p.x_m), static_cast<float>(p.y_m), 0.0f));
  return c;
}
}  // namespace

IcpResult icp_register_2d(const std::vector<Point2>& source, const std::vector<Point2>& target,
                          const Pose2& initial, const IcpParams& params) {
  IcpResult r;
  if (source.size() < 3 || target.size() < 3) {
    r.problem = "too few points (source " + std::to_string(source.size()) + ", target " +
                std::to_string(target.size()) + ")";
    return r;
  }
  auto src = to_cloud(source), tgt = to_cloud(target);
  pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> icp;
  icp.setTransformationEstimation(
      pcl::registration::TransformationEstimation2D<pcl::PointXYZ, pcl::PointXYZ>::Ptr(
          new pcl::registration::TransformationEstimation2D<pcl::PointXYZ, pcl::PointXYZ>));
  icp.setInputSource(src);
  icp.setInputTarget(tgt);
  icp.setMaxCorrespondenceDistance(params.max_correspondence_m);
  icp.setMaximumIterations(params.max_iterations);
  icp.setTransformationEpsilon(1e-10);
  icp.setEuclideanFitnessEpsilon(1e-10);
  Eigen::Matrix4f guess = Eigen::Matrix4f::Identity();
  const float c = static_cast<float>(std::cos(initial.yaw_rad)), s = static_cast<float>(std::sin(initial.yaw_rad));
  guess(0, 0) = c; guess(0, 1) = -s; guess(1, 0) = s; guess(1, 1) = c;
  guess(0, 3) = static_cast<float>(initial.x_m);
  guess(1, 3) = static_cast<float>(initial.y_m);
  pcl::PointCloud<pcl::PointXYZ> aligned;
  icp.align(aligned, guess);
  r.converged = icp.hasConverged();
  const Eigen::Matrix4f T = icp.getFinalTransformation();
  r.pose = {T(0, 3), T(1, 3), std::atan2(static_cast<double>(T(1, 0)), static_cast<double>(T(0, 0)))};
  // Judge the fit ourselves: inliers and their residual after alignment.
  pcl::KdTreeFLANN<pcl::PointXYZ> kd;
  kd.setInputCloud(tgt);
  std::vector<int> idx(1);
  std::vector<float> d2(1);
  int inliers = 0;
  double sum2 = 0.0;
  for (const auto& p : source) {
    const Point2 q = transform(r.pose, p);
    if (kd.nearestKSearch(pcl::PointXYZ(static_cast<float>(q.x_m), static_cast<float>(q.y_m), 0.0f), 1, idx, d2) < 1)
      continue;
    if (std::sqrt(d2[0]) <= params.inlier_distance_m) {
      ++inliers;
      sum2 += d2[0];
    }
  }
  r.inlier_fraction = static_cast<double>(inliers) / static_cast<double>(source.size());
  r.rms_m = inliers > 0 ? std::sqrt(sum2 / inliers) : INFINITY;
  std::ostringstream why;
  if (!r.converged) why << "ICP did not converge; ";
  if (r.inlier_fraction < params.min_inlier_fraction)
    why << "only " << static_cast<int>(100 * r.inlier_fraction) << " % of points within "
        << params.inlier_distance_m << " m (need " << static_cast<int>(100 * params.min_inlier_fraction) << " %); ";
  if (r.rms_m > params.max_rms_m) why << "residual " << r.rms_m << " m > " << params.max_rms_m << " m; ";
  r.problem = why.str();
  if (!r.problem.empty()) r.problem += "bad fit or initial guess too far off";
  r.ok = r.problem.empty();
  return r;
}

}  // namespace ssm::core::tracking
