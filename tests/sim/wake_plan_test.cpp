#include "wake_plan.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace ssm::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(WakePlan, WithoutSpinSleepsToTheNextEvent) {
  const WakePlan p = plan_wake(1.250, 1.250, 0.0);
  EXPECT_DOUBLE_EQ(p.sleep_until_s, 1.250);
  EXPECT_LE(p.spin_until_s, p.sleep_until_s);
}

TEST(WakePlan, TelegramNextSleepsUntilSpinTimeBeforeItThenSpinsToIt) {
  // Telegram due at 2.0400 s, spin 0.5 ms: sleep to 2.0395, spin to 2.0400.
  const WakePlan p = plan_wake(2.0400, 2.0400, 0.0005);
  EXPECT_DOUBLE_EQ(p.sleep_until_s, 2.0395);
  EXPECT_DOUBLE_EQ(p.spin_until_s, 2.0400);
}

TEST(WakePlan, OtherEventFirstSleepsToItWithoutSpinning) {
  // A robot STATE line at 2.036 s comes before the telegram at 2.040 s.
  const WakePlan p = plan_wake(2.036, 2.040, 0.0005);
  EXPECT_DOUBLE_EQ(p.sleep_until_s, 2.036);
  EXPECT_LE(p.spin_until_s, p.sleep_until_s);
}

TEST(WakePlan, NoTelegramPendingSleepsToTheNextEvent) {
  const WakePlan p = plan_wake(3.0, kInf, 0.0005);
  EXPECT_DOUBLE_EQ(p.sleep_until_s, 3.0);
  EXPECT_LE(p.spin_until_s, p.sleep_until_s);
}

}  // namespace
}  // namespace ssm::sim
