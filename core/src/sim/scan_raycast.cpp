#include "ssm/core/sim/scan_raycast.hpp"

#include <cmath>

namespace ssm::core::inline sim {

std::optional<double> ray_circle(Point2 origin, Point2 dir, const Circle& c) {
  // |o + t d - c|^2 = r^2 with |d| = 1: t^2 + 2 b t + k = 0.
  const Point2 oc = origin - c.centre;
  const double b = dot(oc, dir);
  const double k = dot(oc, oc) - c.radius_m * c.radius_m;
  if (k <= 0.0) return std::nullopt;  // inside the circle
  const double disc = b * b - k;
  if (disc < 0.0) return std::nullopt;
  const double t = -b - std::sqrt(disc);
  if (t <= 0.0) return std::nullopt;
  return t;
}

std::optional<double> ray_segment(Point2 origin, Point2 dir, const Segment& s) {
  const Point2 e = s.b - s.a;
  const double denom = cross(dir, e);
  if (std::abs(denom) < 1e-12) return std::nullopt;  // parallel: grazing beams see nothing
  const Point2 ao = s.a - origin;
  const double t = cross(ao, e) / denom;
  const double u = cross(ao, dir) / denom;
  if (t <= 0.0 || u < 0.0 || u > 1.0) return std::nullopt;
  return t;
}

std::vector<double> raycast(const BeamFan& fan, const Scene& scene) {
  std::vector<double> out(static_cast<std::size_t>(fan.count > 0 ? fan.count : 0), 0.0);
  const Point2 origin{fan.pose.x_m, fan.pose.y_m};
  // Cull circles that cannot be reached, once per scan.
  std::vector<Circle> near;
  near.reserve(scene.circles.size());
  for (const auto& c : scene.circles)
    if (distance(origin, c.centre) - c.radius_m < fan.range_max_m) near.push_back(c);
  for (int i = 0; i < fan.count; ++i) {
    const double a = fan.pose.yaw_rad + fan.angle_min_rad + i * fan.angle_increment_rad;
    const Point2 dir{std::cos(a), std::sin(a)};
    double best = fan.range_max_m;
    bool hit = false;
    for (const auto& c : near)
      if (const auto t = ray_circle(origin, dir, c); t && *t < best) best = *t, hit = true;
    for (const auto& s : scene.segments)
      if (const auto t = ray_segment(origin, dir, s); t && *t < best) best = *t, hit = true;
    out[static_cast<std::size_t>(i)] = hit ? best : 0.0;
  }
  return out;
}

void apply_sensor_noise(std::vector<double>& ranges_m, double noise_m, double dropout_prob,
                        double range_min_m, double range_max_m, std::mt19937_64& rng) {
  std::normal_distribution<double> noise(0.0, noise_m > 0.0 ? noise_m : 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (double& r : ranges_m) {
    // Draw both numbers for every beam so that the sequence does not depend on the scene.
    const double n = noise(rng);
    const double u = uniform(rng);
    if (r <= 0.0) continue;
    if (u < dropout_prob) {
      r = 0.0;
      continue;
    }
    if (noise_m > 0.0) r += n;
    if (r < range_min_m || r > range_max_m) r = 0.0;
  }
}

}  // namespace ssm::core::sim
