#include "ssm/core/tracking/leg_features.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <vector>

#include "ssm/core/tracking/human_grouping.hpp"

namespace ssm::core::inline tracking {
namespace {

struct Circle {
  Point2 centre;
  double radius_m = kMaxCircleRadiusM;
  bool valid = false;
};

// Algebraic (Kasa) fit, x^2 + y^2 + D x + E y + F = 0 by least squares, on
// coordinates relative to the centroid so the 3x3 system stays well scaled.
// Nearly collinear echoes give a huge radius: clipped (a line's "circle").
Circle fit_circle(std::span<const Point2> pts, Point2 mean) {
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atb = Eigen::Vector3d::Zero();
  for (const Point2& p : pts) {
    const double x = p.x_m - mean.x_m, y = p.y_m - mean.y_m;
    const Eigen::Vector3d row(x, y, 1.0);
    ata += row * row.transpose();
    atb -= row * (x * x + y * y);
  }
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(ata);
  // Collinear echoes make the system singular (a zero pivot): no circle.
  const Eigen::Vector3d d = ldlt.vectorD();
  if (ldlt.info() != Eigen::Success || !(d.minCoeff() > 1e-9 * d.maxCoeff())) return {};
  const Eigen::Vector3d s = ldlt.solve(atb);
  const double cx = -0.5 * s(0), cy = -0.5 * s(1);
  const double r2 = cx * cx + cy * cy - s(2);
  if (!std::isfinite(r2) || r2 <= 0.0) return {};
  const double r = std::sqrt(r2);
  if (r > kMaxCircleRadiusM) return {};
  return {{mean.x_m + cx, mean.y_m + cy}, r, true};
}

}  // namespace

LegFeatures leg_features(std::span<const Point2> pts, Point2 scanner) {
  LegFeatures f = LegFeatures::Zero();
  const std::size_t n = pts.size();
  f(kPoints) = static_cast<float>(n);
  f(kCircleRadius) = static_cast<float>(kMaxCircleRadiusM);
  if (n == 0) return f;
  Point2 mean;
  for (const Point2& p : pts) mean = mean + p;
  mean = (1.0 / static_cast<double>(n)) * mean;
  const Point2 first = pts.front(), last = pts.back();
  const double width = distance(first, last);
  f(kWidth) = static_cast<float>(width);
  double spread2 = 0.0;
  for (const Point2& p : pts) spread2 += dot(p - mean, p - mean);
  f(kSpread) = static_cast<float>(std::sqrt(spread2 / static_cast<double>(n)));
  f(kRange) = static_cast<float>(distance(scanner, mean));
  // Boundary: the polyline through the echoes in beam order.
  std::vector<double> steps;
  steps.reserve(n);
  for (std::size_t i = 1; i < n; ++i) steps.push_back(distance(pts[i - 1], pts[i]));
  double length = 0.0;
  for (double s : steps) length += s;
  f(kBoundaryLength) = static_cast<float>(length);
  if (!steps.empty()) {
    const double m = length / static_cast<double>(steps.size());
    double var = 0.0;
    for (double s : steps) var += (s - m) * (s - m);
    f(kBoundaryRegularity) = static_cast<float>(std::sqrt(var / static_cast<double>(steps.size())));
  }
  if (n < 3) return f;
  const std::vector<Point2> copy(pts.begin(), pts.end());
  const double thick = thickness_m(copy);
  f(kThickness) = static_cast<float>(thick);
  f(kLinearity) = static_cast<float>(width > 1e-6 ? thick / width : 0.0);
  const Circle c = fit_circle(pts, mean);
  if (c.valid) {
    double res2 = 0.0;
    for (const Point2& p : pts) {
      const double d = distance(p, c.centre) - c.radius_m;
      res2 += d * d;
    }
    f(kCircleRadius) = static_cast<float>(c.radius_m);
    f(kCircleResidual) = static_cast<float>(std::sqrt(res2 / static_cast<double>(n)));
  } else {
    f(kCircleResidual) = static_cast<float>(thick);   // the line is the fit
  }
  // Bulge: depth before the chord, on the scanner's side (a convex front faces the scanner).
  if (width > 1e-6) {
    const Point2 along = (1.0 / width) * (last - first);
    Point2 normal{-along.y_m, along.x_m};
    if (dot(normal, scanner - first) < 0.0) normal = -1.0 * normal;
    double depth = 0.0;
    for (const Point2& p : pts) depth += dot(p - first, normal);
    f(kBulge) = static_cast<float>(depth / static_cast<double>(n));
  }
  // Inscribed angles over the inner echoes.
  double sum = 0.0, sum2 = 0.0;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const Point2 a = first - pts[i], b = last - pts[i];
    const double ang = std::atan2(std::abs(a.x_m * b.y_m - a.y_m * b.x_m), dot(a, b));
    sum += ang;
    sum2 += ang * ang;
  }
  const double m = sum / static_cast<double>(n - 2);
  f(kInscribedAngleMean) = static_cast<float>(m);
  f(kInscribedAngleStd) = static_cast<float>(std::sqrt(std::max(0.0, sum2 / static_cast<double>(n - 2) - m * m)));
  return f;
}

}  // namespace ssm::core::tracking
