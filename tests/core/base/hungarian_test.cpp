#include "ssm/core/base/hungarian.hpp"

#include <gtest/gtest.h>

using namespace ssm::core;

TEST(Hungarian, SquareOptimumByHand) {
  // Rows 0..2: the optimum 0->1 (1), 1->0 (2), 2->2 (2) = 5; greedy on the
  // smallest cell (1,1)=0 would force a worse total.
  const std::vector<double> c{4, 1, 3,
                              2, 0, 5,
                              3, 2, 2};
  const Assignment a = solve_assignment(c, 3, 3);
  EXPECT_EQ(a.row_to_col, (std::vector<int>{1, 0, 2}));
  EXPECT_DOUBLE_EQ(a.total_cost, 5.0);
}

TEST(Hungarian, BeatsGreedy) {
  const std::vector<double> c{1, 2,
                              2, 100};
  const Assignment a = solve_assignment(c, 2, 2);
  EXPECT_EQ(a.row_to_col, (std::vector<int>{1, 0}));
  EXPECT_DOUBLE_EQ(a.total_cost, 4.0);
}

TEST(Hungarian, RectangularBothWays) {
  const std::vector<double> wide{5, 1, 9};   // 1 x 3
  EXPECT_EQ(solve_assignment(wide, 1, 3).row_to_col, (std::vector<int>{1}));
  const std::vector<double> tall{5, 1, 9};   // 3 x 1
  EXPECT_EQ(solve_assignment(tall, 3, 1).row_to_col, (std::vector<int>{-1, 0, -1}));
}

TEST(Hungarian, GatedPairsAreNeverAssigned) {
  // Row 1 can only take column 0 above the gate: it stays unassigned and row 0 keeps col 0.
  const std::vector<double> c{1, 50,
                              20, 60};
  const Assignment a = solve_assignment(c, 2, 2, 10.0);
  EXPECT_EQ(a.row_to_col, (std::vector<int>{0, -1}));
  EXPECT_DOUBLE_EQ(a.total_cost, 1.0);
}

TEST(Hungarian, EmptyAndNonFinite) {
  EXPECT_TRUE(solve_assignment({}, 0, 0).row_to_col.empty());
  EXPECT_EQ(solve_assignment({}, 2, 0).row_to_col, (std::vector<int>{-1, -1}));
  const std::vector<double> c{std::numeric_limits<double>::quiet_NaN(), 3};
  EXPECT_EQ(solve_assignment(c, 1, 2).row_to_col, (std::vector<int>{1}));
}
