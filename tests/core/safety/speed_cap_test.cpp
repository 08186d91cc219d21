#include "ssm/core/safety/speed_cap.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ssm::core {
namespace {

TEST(SpeedCap, CapsWithoutSlowingSlowerPrograms) {
  EXPECT_DOUBLE_EQ(slow_override(0.25, 0.5), 0.5);   // 0.5 m/s program capped at 0.25
  EXPECT_DOUBLE_EQ(slow_override(0.25, 1.0), 0.25);
  EXPECT_DOUBLE_EQ(slow_override(0.25, 0.2), 1.0);   // already slower: not slowed further
  EXPECT_DOUBLE_EQ(slow_override(0.25, 0.25), 1.0);
  EXPECT_DOUBLE_EQ(slow_override(0.3, 0.0), 1.0);    // not moving: nothing to cap
}

TEST(SpeedCap, FailsClosed) {
  EXPECT_DOUBLE_EQ(slow_override(0.0, 0.5), 0.0);
  EXPECT_DOUBLE_EQ(slow_override(-1.0, 0.5), 0.0);
  EXPECT_DOUBLE_EQ(slow_override(NAN, 0.5), 0.0);
  EXPECT_DOUBLE_EQ(slow_override(0.25, NAN), 0.0);
  EXPECT_DOUBLE_EQ(slow_override(INFINITY, 0.5), 1.0);
}

}  // namespace
}  // namespace ssm::core
