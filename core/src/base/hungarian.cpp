#include "ssm/core/base/hungarian.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ssm::core::inline base {

Assignment solve_assignment(const std::vector<double>& cost, int rows, int cols, double gate) {
  Assignment out;
  out.row_to_col.assign(static_cast<std::size_t>(std::max(rows, 0)), -1);
  if (rows <= 0 || cols <= 0) return out;
  // Square matrix of size n; gated and padding cells cost `big`, so that
  // forbidden pairs are only taken when nothing else is possible and are
  // then dropped.
  const int n = std::max(rows, cols);
  double max_ok = 0.0;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const double v = cost[static_cast<std::size_t>(r) * cols + c];
      if (std::isfinite(v) && v <= gate) max_ok = std::max(max_ok, std::abs(v));
    }
  const double big = (max_ok + 1.0) * (n + 1);
  auto a = [&](int r, int c) -> double {
    if (r >= rows || c >= cols) return big;
    const double v = cost[static_cast<std::size_t>(r) * cols + c];
    return (std::isfinite(v) && v <= gate) ? v : big;
  };
  // e-maxx formulation, 1-based, potentials u/v, p[j] = row matched to column j.
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(n + 1, 0.0), v(n + 1, 0.0), minv(n + 1);
  std::vector<int> p(n + 1, 0), way(n + 1, 0);
  std::vector<char> used(n + 1);
  for (int i = 1; i <= n; ++i) {
    p[0] = i;
    int j0 = 0;
    std::fill(minv.begin(), minv.end(), inf);
    std::fill(used.begin(), used.end(), 0);
    do {
      used[j0] = 1;
      const int i0 = p[j0];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= n; ++j) {
        if (used[j]) continue;
        const double cur = a(i0 - 1, j - 1) - u[i0] - v[j];
        if (cur < minv[j]) {
          minv[j] = cur;
          way[j] = j0;
        }
        if (minv[j] < delta) {
          delta = minv[j];
          j1 = j;
        }
      }
      for (int j = 0; j <= n; ++j) {
        if (used[j]) {
          u[p[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (p[j0] != 0);
    do {
      const int j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  for (int j = 1; j <= n; ++j) {
    const int r = p[j] - 1, c = j - 1;
    if (r < rows && c < cols) {
      const double val = cost[static_cast<std::size_t>(r) * cols + c];
      if (std::isfinite(val) && val <= gate) {
        out.row_to_col[r] = c;
        out.total_cost += val;
      }
    }
  }
  return out;
}

}  // namespace ssm::core::base
