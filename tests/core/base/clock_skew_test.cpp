#include "ssm/core/base/clock_skew.hpp"

#include <gtest/gtest.h>

namespace ssm::core {
namespace {

constexpr TimeUs kT0 = 1'700'000'000'000'000;

TEST(ClockSkew, NothingBeforeTheFirstMessage) {
  ClockSkewEstimator e(2'000'000);
  EXPECT_FALSE(e.ahead_us(0));
  EXPECT_EQ(e.to_local(kT0, 0), kT0);
}

TEST(ClockSkew, SenderAheadIsFoundFromTheSmallestTransit) {
  // Sender 300 ms ahead; transit 0.1 ms at best, up to 2 ms.
  ClockSkewEstimator e(2'000'000);
  const DurationUs transits[] = {2'000, 100, 900, 1'500};
  TimeUs mono = 0;
  for (DurationUs transit : transits) {
    const TimeUs sent_true = kT0 + mono;
    e.add(sent_true + transit, sent_true + 300'000, mono);
    mono += 40'000;
  }
  // ahead = 300 ms - 0.1 ms: the offset, short by the smallest transit.
  EXPECT_EQ(*e.ahead_us(mono), 300'000 - 100);
  // A utime 0.5 s old on the sender's clock is 0.5 s old on ours (less 0.1 ms).
  const TimeUs now = kT0 + mono;
  const TimeUs sender_utime = now + 300'000 - 500'000;
  EXPECT_EQ(now - e.to_local(sender_utime, mono), 500'000 - 100);
}

TEST(ClockSkew, SenderBehindGivesANegativeOffsetAndTheRightAge) {
  ClockSkewEstimator e(2'000'000);
  e.add(kT0 + 200, kT0 - 300'000, 0);  // sender 300 ms behind, 0.2 ms transit
  EXPECT_EQ(*e.ahead_us(0), -300'200);
  // Raw age of a 0.1 s old sample would be 0.4 s; corrected it is 0.1 s (less transit).
  const TimeUs sender_utime = kT0 - 300'000 - 100'000;
  EXPECT_EQ(kT0 - e.to_local(sender_utime, 0), 100'000 - 200);
}

TEST(ClockSkew, AClockStepIsFollowedOnceTheWindowHasPassed) {
  ClockSkewEstimator e(1'000'000);
  TimeUs mono = 0;
  for (int i = 0; i < 25; ++i, mono += 40'000) e.add(kT0 + mono + 100, kT0 + mono, mono);
  EXPECT_EQ(*e.ahead_us(mono), -100);
  // The sender's clock steps back 10 s: its messages now look 10 s older...
  for (int i = 0; i < 10; ++i, mono += 40'000) e.add(kT0 + mono + 100, kT0 + mono - 10'000'000, mono);
  // ...but the old samples hold the minimum until they leave the window
  // (meanwhile the ages look larger: fail-safe, stale -> STOP).
  EXPECT_EQ(*e.ahead_us(mono), -100);
  for (int i = 0; i < 30; ++i, mono += 40'000) e.add(kT0 + mono + 100, kT0 + mono - 10'000'000, mono);
  EXPECT_EQ(*e.ahead_us(mono), -10'000'100);
  // A step forward shows at once: the minimum follows a smaller difference immediately.
  e.add(kT0 + mono + 100, kT0 + mono + 10'000'000, mono);
  EXPECT_EQ(*e.ahead_us(mono), 10'000'000 - 100);
}

TEST(ClockSkew, WindowEmptiesWithoutMessages) {
  ClockSkewEstimator e(1'000'000);
  e.add(kT0, kT0, 0);
  EXPECT_TRUE(e.ahead_us(1'000'000));
  EXPECT_FALSE(e.ahead_us(1'000'001));
}

}  // namespace
}  // namespace ssm::core
