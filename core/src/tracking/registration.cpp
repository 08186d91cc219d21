#include "ssm/core/tracking/registration.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <stdexcept>
#include <string>

namespace ssm::core::inline tracking {

RigidFit fit_rigid_2d(const std::vector<Point2>& from, const std::vector<Point2>& to) {
  if (from.size() != to.size())
    throw std::invalid_argument("point pairs: " + std::to_string(from.size()) + " vs " +
                                std::to_string(to.size()) + " points");
  if (from.size() < 3)
    throw std::invalid_argument("need at least 3 point pairs, got " + std::to_string(from.size()));
  const long n = static_cast<long>(from.size());
  Eigen::Matrix<double, 2, Eigen::Dynamic> src(2, n), dst(2, n);
  for (long i = 0; i < n; ++i) {
    src.col(i) << from[i].x_m, from[i].y_m;
    dst.col(i) << to[i].x_m, to[i].y_m;
  }
  const Eigen::Vector2d mean = src.rowwise().mean();
  if ((src.colwise() - mean).colwise().norm().maxCoeff() < 1e-3)
    throw std::invalid_argument("points are all in one place: the rotation is undetermined");
  const Eigen::Matrix3d T = Eigen::umeyama(src, dst, false);
  RigidFit fit;
  fit.transform = {T(0, 2), T(1, 2), std::atan2(T(1, 0), T(0, 0))};
  double sum2 = 0.0;
  for (long i = 0; i < n; ++i) {
    const double r = distance(transform(fit.transform, from[i]), to[i]);
    fit.residuals_m.push_back(r);
    sum2 += r * r;
    fit.max_m = std::max(fit.max_m, r);
  }
  fit.rms_m = std::sqrt(sum2 / static_cast<double>(n));
  return fit;
}

}  // namespace ssm::core::tracking
