#include "frame_timer.hpp"

#include <gtest/gtest.h>

#include <chrono>

namespace ssm::tracker {

namespace {
// Keeps this thread busy for about `ms` of wall time.
void spin_ms(int ms) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
  volatile std::uint64_t x = 0;
  while (std::chrono::steady_clock::now() < until) x = x + 1;
}
}  // namespace

TEST(FrameTimer, MeasuresThreadCpuTimeNoMoreThanWallTime) {
  const auto wall0 = std::chrono::steady_clock::now();
  const FrameTimer timer(true);
  spin_ms(3);
  const std::int64_t first_us = timer.elapsed_us();
  spin_ms(3);
  const std::int64_t second_us = timer.elapsed_us();
  const auto wall_us =
      std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - wall0).count();
  EXPECT_GT(first_us, 0);
  EXPECT_GT(second_us, first_us);  // both reads are from the same start
  EXPECT_LE(second_us, wall_us + 1);
}

TEST(FrameTimer, DisabledIsAlwaysZero) {
  const FrameTimer timer(false);
  spin_ms(2);
  EXPECT_EQ(timer.elapsed_us(), 0);
  spin_ms(1);
  EXPECT_EQ(timer.elapsed_us(), 0);
}

}  // namespace ssm::tracker
