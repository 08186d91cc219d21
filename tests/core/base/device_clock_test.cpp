#include "ssm/core/base/device_clock.hpp"

#include <gtest/gtest.h>

namespace ssm::core {
namespace {

TEST(DeviceClockUnwrapper, WrapsAfter2To32AndRestartsOnSmallBackSteps) {
  DeviceClockUnwrapper u;
  EXPECT_EQ(u.unwrap(0xFFFFFF00u), 0xFFFFFF00ll);
  EXPECT_EQ(u.unwrap(0x00000100u), 0x100000100ll);  // wrapped: 512 us later
  EXPECT_EQ(u.unwrap(0x00009C40u), 0x100009C40ll);
  EXPECT_EQ(u.restarts(), 0);
  EXPECT_EQ(u.unwrap(0x00000010u), 0x10ll);  // stepped back 40 ms: device restarted
  EXPECT_EQ(u.restarts(), 1);
}

TEST(DeviceClockUnwrapper, LaterTimeFollowsAcrossTheWrap) {
  // Scan measured just before the wrap, transmitted 200 ms later, after it.
  const DeviceClockUnwrapper u;
  EXPECT_EQ(u.later(0xFFFF0000ll, 0xFFFF0000u, 0x0002D2C0u), 0xFFFF0000ll + 0x10000 + 0x2D2C0);
  EXPECT_EQ(u.later(5000, 5000u, 205000u), 205000);
}

TEST(DeviceClockUnwrapper, SCIPMillisecondClockWrapsAfter2To24Ms) {
  // A Hokuyo timestamp counts ms in 24 bits: 16777215 ms is the last value
  // before 0, 4.66 h after start-up. Given in us: raw ms x 1000.
  DeviceClockUnwrapper u(DeviceClockUnwrapper::kRange24MsUs);
  const std::int64_t last = 16'777'215'000;  // (2^24 - 1) ms
  EXPECT_EQ(u.unwrap(last - 25'000), last - 25'000);
  EXPECT_EQ(u.unwrap(last), last);
  EXPECT_EQ(u.unwrap(24'000), 16'777'216'000 + 24'000);  // 25 ms after the previous scan
  EXPECT_EQ(u.restarts(), 0);
  // 2^24 ms later than a time just before the wrap is 25 ms on, not 4.66 h back.
  EXPECT_EQ(u.later(last, last, 24'000), last + 25'000);
  EXPECT_EQ(u.unwrap(1'000), 1'000);  // stepped back 23 ms: a restart
  EXPECT_EQ(u.restarts(), 1);
}

}  // namespace
}  // namespace ssm::core
