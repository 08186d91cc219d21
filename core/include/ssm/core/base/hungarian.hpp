#pragma once
// Globally optimal assignment (Hungarian / Kuhn-Munkres with potentials,
// O(n^2 m)) on a rectangular cost matrix, with gating: pairs whose cost is
// above the gate (or not finite) are never assigned.
#include <vector>

namespace ssm::core::inline base {

struct Assignment {
  std::vector<int> row_to_col;   // -1 when the row is unassigned
  double total_cost = 0.0;       // over assigned pairs
};

// cost is rows x cols, row-major (cost[r * cols + c]).
Assignment solve_assignment(const std::vector<double>& cost, int rows, int cols,
                            double gate = 1e18);

}  // namespace ssm::core::base
