#include "ssm/core/devices/ack_tracker.hpp"

#include <gtest/gtest.h>

namespace ssm::core {
namespace {

using robot_line::BridgeOp;
constexpr TimeUs kT0 = 5'000'000;

TEST(AckTracker, OnTimeMissingLateAndUnknown) {
  AckTracker t(100'000);
  t.sent(1, BridgeOp::kHeartbeat, kT0);
  t.sent(2, BridgeOp::kStop, kT0 + 10'000);
  t.sent(3, BridgeOp::kResume, kT0 + 20'000);
  EXPECT_EQ(t.next_deadline_us(), kT0 + 100'001);
  auto o = t.acked(1, kT0 + 4'000);
  EXPECT_EQ(o.result, AckTracker::Result::kOnTime);
  EXPECT_EQ(o.latency_us, 4'000);
  EXPECT_EQ(o.op, BridgeOp::kHeartbeat);
  // At exactly the timeout the ACK of 2 is not yet missing; just after it is.
  EXPECT_TRUE(t.expire(kT0 + 110'000).empty());
  auto overdue = t.expire(kT0 + 110'001);
  ASSERT_EQ(overdue.size(), 1u);
  EXPECT_EQ(overdue[0].seq, 2);
  EXPECT_EQ(overdue[0].op, BridgeOp::kStop);
  EXPECT_TRUE(t.expire(kT0 + 115'000).empty()) << "each missing ACK is reported once";
  o = t.acked(2, kT0 + 150'000);
  EXPECT_EQ(o.result, AckTracker::Result::kLate);
  EXPECT_EQ(o.latency_us, 140'000);
  EXPECT_EQ(t.acked(2, kT0 + 151'000).result, AckTracker::Result::kUnknown) << "acknowledged twice";
  EXPECT_EQ(t.acked(99, kT0 + 151'000).result, AckTracker::Result::kUnknown) << "never sent";
  EXPECT_EQ(t.pending(), 1u);
  t.reset();
  EXPECT_EQ(t.pending(), 0u);
  EXPECT_FALSE(t.next_deadline_us());
}

TEST(AckTracker, StaysBoundedWhenNothingIsAcknowledged) {
  AckTracker t(100'000);
  for (int i = 0; i < 100'000; ++i) {
    t.sent(i, BridgeOp::kHeartbeat, kT0 + TimeUs{i} * 50'000);
    t.expire(kT0 + TimeUs{i} * 50'000);
  }
  EXPECT_LE(t.pending(), 1024u);
}

}  // namespace
}  // namespace ssm::core
