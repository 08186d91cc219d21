#include "ssm/core/safety/slow_resume.hpp"

#include <gtest/gtest.h>

namespace ssm::core {

namespace {
const SpeedDecision kStopD{CommandOp::kStop, 0.0};
const SpeedDecision kRun{CommandOp::kResume, 0.0};
SpeedDecision slow(double v) { return {CommandOp::kSlow, v}; }
}  // namespace

TEST(SlowResume, Restrictiveness) {
  EXPECT_LT(allowed_speed(kStopD), allowed_speed(slow(0.1)));
  EXPECT_LT(allowed_speed(slow(0.1)), allowed_speed(slow(0.25)));
  EXPECT_LT(allowed_speed(slow(0.25)), allowed_speed(kRun));
  EXPECT_EQ(more_restrictive(kRun, slow(0.1)), slow(0.1));
}

TEST(SlowResume, TighteningIsImmediate) {
  ReleaseState s;
  s.in_force = kRun;
  auto r = apply_release_hold(s, slow(0.25), 0, 1'000'000);
  EXPECT_EQ(r.next.in_force, slow(0.25));
  r = apply_release_hold(r.next, kStopD, 10, 1'000'000);
  EXPECT_EQ(r.next.in_force, kStopD);
  EXPECT_FALSE(r.holding);
}

TEST(SlowResume, ReleaseWaitsForHoldAndTakesTheMostRestrictiveTargetSeen) {
  ReleaseState s;  // STOP
  auto r = apply_release_hold(s, kRun, 0, 1'000'000);
  EXPECT_TRUE(r.holding);
  EXPECT_EQ(r.next.in_force, kStopD);
  r = apply_release_hold(r.next, slow(0.1), 400'000, 1'000'000);
  EXPECT_NEAR(r.hold_remaining_s, 0.6, 1e-12);
  r = apply_release_hold(r.next, kRun, 1'000'000, 1'000'000);
  EXPECT_FALSE(r.holding);
  EXPECT_EQ(r.next.in_force, slow(0.1));
}

TEST(SlowResume, ZeroHoldReleasesAtOnce) {
  ReleaseState s;
  EXPECT_EQ(apply_release_hold(s, kRun, 5, 0).next.in_force, kRun);
}

TEST(SlowResume, TighteningCancelsAPendingRelease) {
  ReleaseState s;
  auto r = apply_release_hold(s, kRun, 0, 1'000'000);
  r = apply_release_hold(r.next, kStopD, 500'000, 1'000'000);
  EXPECT_FALSE(r.next.pending);
  r = apply_release_hold(r.next, kRun, 600'000, 1'000'000);
  r = apply_release_hold(r.next, kRun, 1'500'000, 1'000'000);
  EXPECT_EQ(r.next.in_force, kStopD);  // only 0.9 s since the restart
}

}  // namespace ssm::core
