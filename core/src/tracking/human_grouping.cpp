#include "ssm/core/tracking/human_grouping.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace ssm::core::inline tracking {

double thickness_m(const std::vector<Point2>& points) {
  if (points.size() < 3) return 0.0;
  const double n = static_cast<double>(points.size());
  double mx = 0.0, my = 0.0;
  for (const Point2& p : points) {
    mx += p.x_m;
    my += p.y_m;
  }
  mx /= n;
  my /= n;
  double sxx = 0.0, syy = 0.0, sxy = 0.0;
  for (const Point2& p : points) {
    const double dx = p.x_m - mx, dy = p.y_m - my;
    sxx += dx * dx;
    syy += dy * dy;
    sxy += dx * dy;
  }
  // The smaller eigenvalue of the 2x2 covariance: the variance across the best line.
  const double half_trace = 0.5 * (sxx + syy) / n, det = (sxx * syy - sxy * sxy) / (n * n);
  const double across_var = half_trace - std::sqrt(std::max(0.0, half_trace * half_trace - det));
  return std::sqrt(std::max(0.0, across_var));
}

std::vector<Leg> clusters_to_legs(const ForegroundFrame& frame, const Clusters& clusters,
                                  const LegParams& params, int* below_min_probability) {
  if (below_min_probability) *below_min_probability = 0;
  std::vector<Leg> legs;
  legs.reserve(clusters.size());
  std::vector<Point2> echoes;
  for (const auto& c : clusters) {
    if (static_cast<int>(c.size()) < params.min_points) continue;
    // Extent: the largest distance from the first echo (cheap, good enough for a leg).
    double width = 0.0;
    double sx = 0.0, sy = 0.0;
    const Point2 first = frame.points[c.front()].p;
    for (int idx : c) {
      const ForegroundPoint& fp = frame.points[idx];
      width = std::max(width, distance(first, fp.p));
      sx += fp.centre_guess.x_m;
      sy += fp.centre_guess.y_m;
    }
    if (width < params.min_width_m || width > params.max_width_m) continue;
    const bool shape_test = params.min_thickness_ratio > 0.0 && width >= params.straight_min_width_m;
    if (shape_test || params.classifier) {
      echoes.clear();
      for (int idx : c) echoes.push_back(frame.points[idx].p);
    }
    if (shape_test && thickness_m(echoes) < params.min_thickness_ratio * width) continue;
    double probability = 1.0;
    if (params.classifier) {
      // The scanner that saw the first echo: back along its beam by its range.
      const ForegroundPoint& f = frame.points[c.front()];
      const Point2 out = f.centre_guess - f.p;
      const double out_norm = norm(out);
      const Point2 scanner = out_norm > 0.0 ? f.p - (f.range_m / out_norm) * out : Point2{};
      probability = params.classifier->leg_probability(leg_features(echoes, scanner));
      if (probability < params.min_leg_probability) {
        if (below_min_probability) ++*below_min_probability;
        continue;
      }
    }
    const double n = static_cast<double>(c.size());
    legs.push_back({{sx / n, sy / n}, width, static_cast<int>(c.size()), probability});
  }
  return legs;
}

void merge_duplicate_legs(std::vector<Leg>& legs, double merge_distance_m) {
  bool merged = true;
  while (merged) {
    merged = false;
    for (std::size_t i = 0; i < legs.size() && !merged; ++i)
      for (std::size_t j = i + 1; j < legs.size(); ++j) {
        if (distance(legs[i].centre, legs[j].centre) > merge_distance_m) continue;
        const double wi = legs[i].points, wj = legs[j].points, w = wi + wj;
        legs[i].centre = {(wi * legs[i].centre.x_m + wj * legs[j].centre.x_m) / w,
                          (wi * legs[i].centre.y_m + wj * legs[j].centre.y_m) / w};
        legs[i].width_m = std::max(legs[i].width_m, legs[j].width_m);
        legs[i].points += legs[j].points;
        legs[i].probability = std::max(legs[i].probability, legs[j].probability);   // the clearer view
        legs.erase(legs.begin() + static_cast<long>(j));
        merged = true;
        break;
      }
  }
}

std::vector<Human> group_legs(const std::vector<Leg>& legs, const LegParams& params) {
  std::vector<std::tuple<double, int, int>> pairs;
  for (int i = 0; i < static_cast<int>(legs.size()); ++i)
    for (int j = i + 1; j < static_cast<int>(legs.size()); ++j) {
      const double d = distance(legs[i].centre, legs[j].centre);
      if (d <= params.max_leg_separation_m) pairs.emplace_back(d, i, j);
    }
  std::sort(pairs.begin(), pairs.end());
  std::vector<bool> used(legs.size(), false);
  std::vector<Human> humans;
  for (const auto& [d, i, j] : pairs) {
    if (used[i] || used[j]) continue;
    used[i] = used[j] = true;
    const Point2 c = 0.5 * (legs[i].centre + legs[j].centre);
    humans.push_back({c, std::max(params.min_radius_m, 0.5 * d + params.leg_radius_m), 2});
  }
  for (int i = 0; i < static_cast<int>(legs.size()); ++i)
    if (!used[i])
      humans.push_back({legs[i].centre,
                        std::max(params.min_radius_m, 0.5 * legs[i].width_m + params.leg_radius_m), 1});
  return humans;
}

}  // namespace ssm::core::tracking
