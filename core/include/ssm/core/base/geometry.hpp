#pragma once
// Small value types for the plane of the scanners (robot frame, metres) and
// free functions on them. Everything the pipeline measures lives in this plane.
#include <cmath>
#include <numbers>
#include <vector>

namespace ssm::core::inline base {

struct Point2 {
  double x_m = 0.0;
  double y_m = 0.0;

  friend Point2 operator+(Point2 a, Point2 b) { return {a.x_m + b.x_m, a.y_m + b.y_m}; }
  friend Point2 operator-(Point2 a, Point2 b) { return {a.x_m - b.x_m, a.y_m - b.y_m}; }
  friend Point2 operator*(double s, Point2 a) { return {s * a.x_m, s * a.y_m}; }
  friend bool operator==(Point2, Point2) = default;
};

struct Velocity2 {
  double vx_m_s = 0.0;
  double vy_m_s = 0.0;
  friend bool operator==(Velocity2, Velocity2) = default;
};

// A rigid transform of the plane: where a sensor (or frame) sits and which way it faces.
struct Pose2 {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
  friend bool operator==(Pose2, Pose2) = default;
};

struct Circle {
  Point2 centre;
  double radius_m = 0.0;
};

struct Segment {
  Point2 a;
  Point2 b;
};

// Vertices in order; closed implicitly (last connects to first).
using Polygon = std::vector<Point2>;

inline double dot(Point2 a, Point2 b) { return a.x_m * b.x_m + a.y_m * b.y_m; }
inline double cross(Point2 a, Point2 b) { return a.x_m * b.y_m - a.y_m * b.x_m; }
inline double norm(Point2 a) { return std::hypot(a.x_m, a.y_m); }
inline double distance(Point2 a, Point2 b) { return norm(a - b); }
inline double speed(Velocity2 v) { return std::hypot(v.vx_m_s, v.vy_m_s); }

inline double deg_to_rad(double deg) { return deg * std::numbers::pi / 180.0; }
inline double rad_to_deg(double rad) { return rad * 180.0 / std::numbers::pi; }

// Wraps an angle into [-pi, pi).
inline double wrap_angle(double rad) {
  const double two_pi = 2.0 * std::numbers::pi;
  double r = std::fmod(rad + std::numbers::pi, two_pi);
  if (r < 0) r += two_pi;
  return r - std::numbers::pi;
}

// Maps a point given in the frame `pose` into the parent frame.
inline Point2 transform(const Pose2& pose, Point2 local) {
  const double c = std::cos(pose.yaw_rad), s = std::sin(pose.yaw_rad);
  return {pose.x_m + c * local.x_m - s * local.y_m, pose.y_m + s * local.x_m + c * local.y_m};
}

// Maps a parent-frame point into the frame `pose`.
inline Point2 inverse_transform(const Pose2& pose, Point2 world) {
  const double c = std::cos(pose.yaw_rad), s = std::sin(pose.yaw_rad);
  const double dx = world.x_m - pose.x_m, dy = world.y_m - pose.y_m;
  return {c * dx + s * dy, -s * dx + c * dy};
}

// Composition a * b: b expressed in a's frame, result in a's parent frame.
inline Pose2 compose(const Pose2& a, const Pose2& b) {
  const Point2 p = transform(a, {b.x_m, b.y_m});
  return {p.x_m, p.y_m, wrap_angle(a.yaw_rad + b.yaw_rad)};
}

inline Pose2 inverse(const Pose2& p) {
  const double c = std::cos(p.yaw_rad), s = std::sin(p.yaw_rad);
  return {-(c * p.x_m + s * p.y_m), -(-s * p.x_m + c * p.y_m), wrap_angle(-p.yaw_rad)};
}

// Point at `range_m` along bearing `bearing_rad` of a sensor at `pose`.
inline Point2 polar_to_point(const Pose2& pose, double bearing_rad, double range_m) {
  return transform(pose, {range_m * std::cos(bearing_rad), range_m * std::sin(bearing_rad)});
}

inline double distance_to_segment(Point2 p, const Segment& s) {
  const Point2 d = s.b - s.a;
  const double len2 = dot(d, d);
  if (len2 <= 0.0) return distance(p, s.a);
  double t = dot(p - s.a, d) / len2;
  t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
  return distance(p, s.a + t * d);
}

// Signed area (positive when counter-clockwise).
inline double signed_area(const Polygon& poly) {
  double a = 0.0;
  for (std::size_t i = 0, n = poly.size(); i < n; ++i) a += cross(poly[i], poly[(i + 1) % n]);
  return 0.5 * a;
}

// Even-odd rule; points exactly on an edge may go either way.
inline bool contains(const Polygon& poly, Point2 p) {
  bool inside = false;
  for (std::size_t i = 0, n = poly.size(), j = n - 1; i < n; j = i++) {
    const Point2 a = poly[i], b = poly[j];
    if ((a.y_m > p.y_m) != (b.y_m > p.y_m) &&
        p.x_m < (b.x_m - a.x_m) * (p.y_m - a.y_m) / (b.y_m - a.y_m) + a.x_m)
      inside = !inside;
  }
  return inside;
}

// Distance from p to the polygon's boundary (0 for a point inside is NOT implied).
inline double distance_to_boundary(const Polygon& poly, Point2 p) {
  double best = INFINITY;
  for (std::size_t i = 0, n = poly.size(); i < n; ++i) {
    const double d = distance_to_segment(p, {poly[i], poly[(i + 1) % n]});
    if (d < best) best = d;
  }
  return best;
}

// Distance from p to the polygon as a region: 0 inside, else to the boundary.
inline double distance_to_region(const Polygon& poly, Point2 p) {
  return contains(poly, p) ? 0.0 : distance_to_boundary(poly, p);
}

}  // namespace ssm::core::base
