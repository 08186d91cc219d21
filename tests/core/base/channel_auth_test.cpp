#include "ssm/core/base/channel_auth.hpp"

#include <gtest/gtest.h>

namespace ssm::core {
namespace {

constexpr TimeUs kNow = 1'700'000'000'000'000;
constexpr TimeUs kMono = 5'000'000;

ChannelVerifier tracks_verifier() {
  return ChannelVerifier(ChannelPolicy{"TRACKS", "tracker", 2'000'000, 200'000});
}

Envelope from_tracker(std::int64_t seq, TimeUs utime = kNow, TagCheck tag = TagCheck::kValid) {
  return Envelope{"tracker", seq, utime, tag};
}

TEST(ChannelAuth, AcceptsTheConfiguredSenderWithGrowingSequence) {
  auto v = tracks_verifier();
  EXPECT_TRUE(v.check(from_tracker(10), kNow, kMono).accepted);
  EXPECT_TRUE(v.check(from_tracker(11), kNow, kMono).accepted);
  EXPECT_TRUE(v.check(from_tracker(20), kNow, kMono).accepted);  // gaps are fine (lost packets)
  EXPECT_EQ(v.accepted(), 3);
  EXPECT_EQ(v.rejected_total(), 0);
  EXPECT_FALSE(v.rogue(kMono, 1'000'000));
}

TEST(ChannelAuth, EachRejectionHasItsOwnReasonAndCount) {
  auto v = tracks_verifier();
  ASSERT_TRUE(v.check(from_tracker(100), kNow, kMono).accepted);
  struct Case {
    Envelope e;
    Rejection expected;
  };
  const Case cases[] = {
      {from_tracker(101, kNow, TagCheck::kUnsigned), Rejection::kUnsigned},
      {from_tracker(101, kNow, TagCheck::kInvalid), Rejection::kBadTag},
      {Envelope{"tracker_pcl", 101, kNow, TagCheck::kValid}, Rejection::kUnknownSender},
      {from_tracker(100), Rejection::kReplayed},  // same seq again
      {from_tracker(50), Rejection::kReplayed},   // older seq
      {from_tracker(101, kNow - 2'000'001), Rejection::kOutOfWindow},  // yesterday's log
      {from_tracker(101, kNow + 200'001), Rejection::kOutOfWindow},    // stamped ahead
  };
  for (const auto& c : cases) {
    const auto r = c.e;
    const ChannelVerdict verdict = v.check(r, kNow, kMono);
    EXPECT_FALSE(verdict.accepted) << to_string(c.expected);
    EXPECT_EQ(verdict.rejection, c.expected) << to_string(c.expected) << ": " << verdict.detail;
    EXPECT_FALSE(verdict.detail.empty());
  }
  EXPECT_EQ(v.rejected(Rejection::kUnsigned), 1);
  EXPECT_EQ(v.rejected(Rejection::kBadTag), 1);
  EXPECT_EQ(v.rejected(Rejection::kUnknownSender), 1);
  EXPECT_EQ(v.rejected(Rejection::kReplayed), 2);
  EXPECT_EQ(v.rejected(Rejection::kOutOfWindow), 2);
  EXPECT_EQ(v.rejected_total(), 7);
  // Rejected messages never moved the sequence: the next real one is accepted.
  EXPECT_TRUE(v.check(from_tracker(101), kNow, kMono).accepted);
  EXPECT_EQ(*v.last_seq(), 101);
}

TEST(ChannelAuth, WindowEdgesAreInside) {
  auto v = tracks_verifier();
  EXPECT_TRUE(v.check(from_tracker(1, kNow - 2'000'000), kNow, kMono).accepted);
  EXPECT_TRUE(v.check(from_tracker(2, kNow + 200'000), kNow, kMono).accepted);
}

TEST(ChannelAuth, RogueForTheHoldTimeAfterTheLastRejection) {
  auto v = tracks_verifier();
  const DurationUs hold = 1'000'000;
  v.check(from_tracker(1, kNow, TagCheck::kInvalid), kNow, kMono);
  EXPECT_TRUE(v.rogue(kMono, hold));
  EXPECT_TRUE(v.rogue(kMono + 999'999, hold));
  // A valid message does not end it early: the hold runs from the last rejection.
  EXPECT_TRUE(v.check(from_tracker(2), kNow, kMono + 500'000).accepted);
  EXPECT_TRUE(v.rogue(kMono + 999'999, hold));
  v.check(from_tracker(3, kNow, TagCheck::kUnsigned), kNow, kMono + 800'000);
  EXPECT_TRUE(v.rogue(kMono + 1'500'000, hold));
  EXPECT_FALSE(v.rogue(kMono + 1'800'000, hold));
  EXPECT_EQ(v.last_rejected_sender(), "tracker");
}

TEST(ChannelAuth, TwoValidProcessesWithOneNameInterleaveAndAreCaught) {
  // Two trackers with the same name and key: each starts its sequence at its
  // own start-up time, so the older one's messages fall below the newer one's.
  auto v = tracks_verifier();
  int rejected = 0;
  for (int i = 0; i < 10; ++i) {
    if (!v.check(from_tracker(1'000 + i), kNow, kMono + i).accepted) ++rejected;
    if (!v.check(from_tracker(9'000 + i), kNow, kMono + i).accepted) ++rejected;
  }
  EXPECT_EQ(rejected, 9);  // every message of the first after the second appeared
  EXPECT_EQ(v.rejected(Rejection::kReplayed), 9);
}

}  // namespace
}  // namespace ssm::core
