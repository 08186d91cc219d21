#pragma once
// Simulated laser beams: the range along each beam to the nearest circle or
// segment of the scene, then sensor noise. Pure (the random generator is an
// argument, so the same seed gives the same scan).
#include <optional>
#include <random>
#include <vector>

#include "ssm/core/base/geometry.hpp"

namespace ssm::core::inline sim {

struct Scene {
  std::vector<Circle> circles;
  std::vector<Segment> segments;
};

struct BeamFan {
  Pose2 pose;                  // scanner in the scene frame
  double angle_min_rad = 0.0;  // bearing of beam 0 in the scanner frame (CCW)
  double angle_increment_rad = 0.0;
  int count = 0;
  double range_max_m = 0.0;
};

// Distance from `origin` along the unit direction `dir` to the first hit, or
// nothing. A ray starting inside a circle sees nothing of it.
std::optional<double> ray_circle(Point2 origin, Point2 dir, const Circle& c);
std::optional<double> ray_segment(Point2 origin, Point2 dir, const Segment& s);

// True ranges per beam; 0 where nothing lies within range_max_m.
std::vector<double> raycast(const BeamFan& fan, const Scene& scene);

// Adds Gaussian range noise (sigma noise_m) and drops beams with probability
// dropout_prob (range 0); hits are kept in [range_min_m, range_max_m], else 0.
void apply_sensor_noise(std::vector<double>& ranges_m, double noise_m, double dropout_prob,
                        double range_min_m, double range_max_m, std::mt19937_64& rng);

}  // namespace ssm::core::sim
