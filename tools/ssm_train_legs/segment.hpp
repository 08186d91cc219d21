#pragma once
// One laser scan to the clusters the leg classifier is trained on, and the
// labelling of clusters by annotated positions. Pure: no files, no bags.
//
// The segmentation is the public leg_tracker's (laser_processor's
// splitConnected + removeLessThan): echoes in beam order, a new cluster where
// two consecutive echoes are more than jump_m apart (Euclidean), so a beam
// without echo between two close echoes does not split them. Clusters too
// small or too wide to be a leg are dropped here so that training sees the
// clusters the tracker would ask the classifier about.
#include <cstddef>
#include <span>
#include <vector>

#include "ssm/core/base/geometry.hpp"

namespace ssm::tools::train_legs {

struct SegmentParams {
  double jump_m = 0.13;       // the public tracker's cluster_dist_euclid
  int min_points = 3;         // its min_points_per_cluster
  double max_width_m = 0.4;   // first to last echo: wider is no single leg
};

// The beam geometry of a sensor_msgs/LaserScan.
struct ScanGeometry {
  double angle_min_rad = 0, angle_increment_rad = 0;
  double range_min_m = 0, range_max_m = 0;
};

struct Cluster {
  std::vector<core::Point2> points;   // laser frame, beam order
  int first_beam = 0, last_beam = 0;
  core::Point2 centroid() const;
};

// Beam i is at angle_min + i * angle_increment; a range that is not finite,
// <= range_min or >= range_max is no echo (rosbag drivers write both ends of
// the interval for "nothing there").
bool is_echo(const ScanGeometry& g, float range_m);

// The kept clusters of one scan, in beam order.
std::vector<Cluster> segment_scan(const ScanGeometry& g, std::span<const float> ranges_m, const SegmentParams& p);

// Indices of the clusters whose centroid is within match_m of one of the
// positions (a cluster counts once however many positions are near it).
std::vector<std::size_t> clusters_near(std::span<const Cluster> clusters, std::span<const core::Point2> positions,
                                       double match_m);

// Keeps every n-th of the negative clusters seen so far across a bag (the
// 1st, the n+1-th, ...): empty-room scans repeat the same furniture, so
// neighbours add little but weight.
class Undersampler {
 public:
  explicit Undersampler(int n) : n_(n < 1 ? 1 : n) {}
  bool keep() { return seen_++ % n_ == 0; }

 private:
  long long n_, seen_ = 0;
};

}  // namespace ssm::tools::train_legs
