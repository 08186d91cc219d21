#include "ssm/core/base/backoff.hpp"

#include <gtest/gtest.h>

namespace ssm::core {
namespace {

TEST(Backoff, DoublesUpToTheCeilingAndResetsOnSuccess) {
  Backoff b(100'000, 2'000'000);
  EXPECT_EQ(b.failed(0), 100'000);
  EXPECT_EQ(b.failed(0), 200'000);
  EXPECT_EQ(b.failed(0), 400'000);
  EXPECT_EQ(b.failed(0), 800'000);
  EXPECT_EQ(b.failed(0), 1'600'000);
  EXPECT_EQ(b.failed(0), 2'000'000);
  EXPECT_EQ(b.failed(10), 2'000'010);
  for (int i = 0; i < 100; ++i) b.failed(0);  // no overflow after many failures
  EXPECT_EQ(b.current_us(), 2'000'000);
  b.succeeded();
  EXPECT_EQ(b.failed(5), 100'005);
}

}  // namespace
}  // namespace ssm::core
