#include "ssm/core/cell/velocity_filter.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ssm::core {
namespace {

TEST(VelocityFilter, ConstantSpeedRampIsExactFromTheSecondSample) {
  VelocityFilter f({0.02, 0.5});
  EXPECT_FALSE(f.valid());
  EXPECT_EQ(f.update(10.0, {1.0, 2.0}), VelocityFilter::Update::kFirst);
  EXPECT_FALSE(f.valid());
  // 0.8 m/s along x, -0.3 m/s along y, sampled every 8 ms.
  for (int k = 1; k <= 50; ++k) {
    const double t = 10.0 + 0.008 * k;
    EXPECT_EQ(f.update(t, {1.0 + 0.8 * 0.008 * k, 2.0 - 0.3 * 0.008 * k}), VelocityFilter::Update::kFiltered);
    EXPECT_NEAR(f.velocity().vx_m_s, 0.8, 1e-9);
    EXPECT_NEAR(f.velocity().vy_m_s, -0.3, 1e-9);
  }
  EXPECT_TRUE(f.valid());
}

TEST(VelocityFilter, StartOfMotionFollowsTheFirstOrderStepResponse) {
  // Standing, then 1 m/s from t = 0. With dt = 10 ms and tau = 20 ms each
  // step keeps exp(-0.5) of the remaining error: v_k = 1 - exp(-0.5 k).
  VelocityFilter f({0.02, 0.5});
  f.update(-0.02, {0, 0});
  f.update(-0.01, {0, 0});
  f.update(0.0, {0, 0});
  EXPECT_DOUBLE_EQ(f.velocity().vx_m_s, 0.0);
  for (int k = 1; k <= 10; ++k) {
    f.update(0.01 * k, {0.01 * k, 0});
    EXPECT_NEAR(f.velocity().vx_m_s, 1.0 - std::exp(-0.5 * k), 1e-9) << k;
  }
  EXPECT_NEAR(f.velocity().vx_m_s, 0.993262, 1e-6);  // 1 - e^-5
}

TEST(VelocityFilter, RepeatedAndOutOfOrderTimestampsAreIgnored) {
  VelocityFilter f({0.0, 0.5});  // raw differences: easy to predict
  f.update(1.00, {0, 0});
  f.update(1.01, {0.01, 0});
  EXPECT_NEAR(f.velocity().vx_m_s, 1.0, 1e-9);
  // Same timestamp, different position: no division by zero, no change.
  EXPECT_EQ(f.update(1.01, {5.0, 0}), VelocityFilter::Update::kIgnored);
  EXPECT_EQ(f.update(1.005, {-3.0, 0}), VelocityFilter::Update::kIgnored);
  EXPECT_NEAR(f.velocity().vx_m_s, 1.0, 1e-9);
  // The next difference is taken from the last accepted sample (1.01, 0.01).
  f.update(1.02, {0.03, 0});
  EXPECT_NEAR(f.velocity().vx_m_s, 2.0, 1e-9);
  EXPECT_EQ(f.update(NAN, {0, 0}), VelocityFilter::Update::kIgnored);
  EXPECT_EQ(f.update(1.03, {NAN, 0}), VelocityFilter::Update::kIgnored);
  EXPECT_TRUE(std::isfinite(f.velocity().vx_m_s));
}

TEST(VelocityFilter, TinyTimeStepsCannotBlowUpTheEstimate) {
  // A 1 us step with 1 mm of noise would be 1000 m/s raw; the filter weights
  // it by dt / tau, so the estimate moves by about noise / tau = 0.05 m/s.
  VelocityFilter f({0.02, 0.5});
  f.update(0.0, {0, 0});
  f.update(0.01, {0, 0});
  f.update(0.010001, {0.001, 0});
  EXPECT_LT(std::abs(f.velocity().vx_m_s), 0.06);
}

TEST(VelocityFilter, ALongGapRestartsFromThePlainDifference) {
  VelocityFilter f({0.02, 0.5});
  f.update(0.0, {0, 0});
  f.update(0.01, {0.01, 0});  // 1 m/s
  EXPECT_EQ(f.update(2.01, {0.01, 1.0}), VelocityFilter::Update::kRestarted);
  EXPECT_NEAR(f.velocity().vx_m_s, 0.0, 1e-12);
  EXPECT_NEAR(f.velocity().vy_m_s, 0.5, 1e-12);
  f.reset();
  EXPECT_FALSE(f.valid());
  EXPECT_EQ(f.velocity(), (Velocity2{}));
}

}  // namespace
}  // namespace ssm::core
