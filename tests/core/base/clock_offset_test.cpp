#include "ssm/core/base/clock_offset.hpp"

#include <gtest/gtest.h>

namespace ssm::core {
namespace {

TEST(ClockOffset, TracksTheDelayFloorNotTheJitter) {
  ClockOffsetEstimator est(100.0);
  const TimeUs offset = 5'000'000'000;  // host = device + 5000 s
  // Delays: 3 ms, then 1 ms (the floor), then 7 ms and 2 ms.
  EXPECT_EQ(est.update(0, offset + 3000), offset + 3000);
  EXPECT_EQ(est.update(40'000, offset + 40'000 + 1000), offset + 40'000 + 1000);
  // A later, slower message must not pull the estimate up by its delay: the
  // estimate may rise only by 100 ppm of 40 ms = 4 us.
  EXPECT_EQ(est.update(80'000, offset + 80'000 + 7000), offset + 80'000 + 1004);
  EXPECT_EQ(est.offset_us(), offset + 1004);
  EXPECT_EQ(est.update(120'000, offset + 120'000 + 2000), offset + 120'000 + 1008);
}

TEST(ClockOffset, FollowsADriftingDeviceClock) {
  // Device clock runs 50 ppm slow: host advances 1.00005 s per device second.
  ClockOffsetEstimator est(100.0);
  TimeUs mapped = 0, host = 0;
  for (int i = 0; i <= 2500; ++i) {  // 100 s at 25 Hz, constant 2 ms delay
    const TimeUs device = i * 40'000;
    host = 1'000'000'000 + device + device / 20'000 + 2000;
    mapped = est.update(device, host);
  }
  // The estimate stays within a few us of the true arrival-minus-delay floor.
  EXPECT_NEAR(static_cast<double>(host - mapped), 0.0, 50.0);
}

TEST(ClockOffset, DeviceClockResetRestartsTheEstimate) {
  ClockOffsetEstimator est;
  est.update(10'000'000, 50'000'000);
  est.update(10'040'000, 50'040'000);
  EXPECT_EQ(est.resets(), 0);
  // The device restarts: its clock goes back to 0.
  EXPECT_EQ(est.update(0, 50'100'000), 50'100'000);
  EXPECT_EQ(est.resets(), 1);
  EXPECT_EQ(est.to_host(40'000), 50'140'000);
}

}  // namespace
}  // namespace ssm::core
