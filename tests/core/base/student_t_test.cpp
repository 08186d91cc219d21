#include "ssm/core/base/student_t.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ssm::core {

// Reference quantiles from standard t tables.
TEST(StudentT, QuantilesMatchTables) {
  EXPECT_NEAR(student_t_quantile(0.975, 5), 2.5706, 1e-4);
  EXPECT_NEAR(student_t_quantile(0.95, 1), 6.3138, 1e-4);
  EXPECT_NEAR(student_t_quantile(0.999, 1), 318.309, 1e-2);
  EXPECT_NEAR(student_t_quantile(0.999, 10), 4.1437, 1e-4);
  EXPECT_NEAR(student_t_quantile(0.999, 27), 3.4210, 1e-4);
  EXPECT_NEAR(student_t_quantile(0.995, 30), 2.7500, 1e-4);
  EXPECT_NEAR(student_t_quantile(0.999, 1e6), 3.0902, 1e-3);  // -> normal
  EXPECT_NEAR(student_t_quantile(0.025, 5), -2.5706, 1e-4);
  EXPECT_EQ(student_t_quantile(0.5, 3), 0.0);
  EXPECT_TRUE(std::isnan(student_t_quantile(1.0, 3)));
}

TEST(StudentT, CdfOfOneDofIsTheCauchyCdf) {
  for (double t : {-3.0, -0.5, 0.0, 1.0, 4.0})
    EXPECT_NEAR(student_t_cdf(t, 1.0), 0.5 + std::atan(t) / M_PI, 1e-12);
}

TEST(StudentT, IncompleteBetaSymmetry) {
  EXPECT_NEAR(incomplete_beta(2.0, 3.0, 0.4) + incomplete_beta(3.0, 2.0, 0.6), 1.0, 1e-12);
  // I_x(1, b) = 1 - (1 - x)^b.
  EXPECT_NEAR(incomplete_beta(1.0, 3.0, 0.2), 1.0 - std::pow(0.8, 3), 1e-12);
}

}  // namespace ssm::core
