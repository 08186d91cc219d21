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
  EXPECT_EQ(DeviceClockUnwrapper::later(0xFFFF0000ll, 0xFFFF0000u, 0x0002D2C0u), 0xFFFF0000ll + 0x10000 + 0x2D2C0);
  EXPECT_EQ(DeviceClockUnwrapper::later(5000, 5000u, 205000u), 205000);
}

}  // namespace
}  // namespace ssm::core
