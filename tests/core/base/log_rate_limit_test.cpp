#include "ssm/core/base/log_rate_limit.hpp"

#include <gtest/gtest.h>

#include <string>

namespace ssm::core {
namespace {

TEST(LogRateLimit, OneLinePerKeyPerPeriod) {
  LogRateLimit limit(1'000'000);
  EXPECT_TRUE(limit.allow("TRACKS", 10));
  EXPECT_FALSE(limit.allow("TRACKS", 10 + 999'999));
  EXPECT_TRUE(limit.allow("TRACKS", 10 + 1'000'000));  // exactly one period later
  EXPECT_FALSE(limit.allow("TRACKS", 10 + 1'500'000));
  // Another key has its own period.
  EXPECT_TRUE(limit.allow("OCCLUSION", 10 + 1'500'000));
}

TEST(LogRateLimit, PeriodCountsFromTheLastAllowedLine) {
  LogRateLimit limit(100);
  EXPECT_TRUE(limit.allow(0));
  EXPECT_FALSE(limit.allow(99));   // a refused call does not restart the period
  EXPECT_TRUE(limit.allow(100));
  EXPECT_FALSE(limit.allow(150));
  EXPECT_TRUE(limit.allow(200));
}

TEST(LogRateLimit, DistinctKeysAreBounded) {
  LogRateLimit limit(1'000'000, 4);
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(limit.allow("sender" + std::to_string(i), 0));
  EXPECT_FALSE(limit.allow("sender0", 1));
  // A fifth key resets the table, so sender0 may be logged again: the bound
  // trades a few extra lines for memory that a flood of names cannot grow.
  EXPECT_TRUE(limit.allow("sender4", 2));
  EXPECT_TRUE(limit.allow("sender0", 3));
}

}  // namespace
}  // namespace ssm::core
