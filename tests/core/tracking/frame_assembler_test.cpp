#include "ssm/core/tracking/frame_assembler.hpp"

#include <gtest/gtest.h>

using namespace ssm::core;

namespace {
constexpr TimeUs kT0 = 1'700'000'000'000'000;
Scan scan(const char* id, TimeUs t) { return {id, t, 0, 0, {}}; }
AssemblerParams params() { return {0.03, 0.2}; }
}  // namespace

TEST(FrameAssembler, BothScannersMakeOneFrame) {
  FrameAssembler fa({"left", "right"}, params());
  std::vector<Frame> out;
  EXPECT_EQ(fa.add(scan("left", kT0), kT0 + 200'000, out), AddResult::accepted);
  EXPECT_TRUE(out.empty());
  fa.add(scan("right", kT0 + 20'000), kT0 + 220'000, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].count(), 2);
  EXPECT_EQ(out[0].stamp_us, kT0 + 20'000);
}

TEST(FrameAssembler, DuplicateAndOutOfOrderRejected) {
  FrameAssembler fa({"left"}, params());
  std::vector<Frame> out;
  fa.add(scan("left", kT0), kT0, out);
  EXPECT_EQ(fa.add(scan("left", kT0), kT0 + 1, out), AddResult::duplicate);
  EXPECT_EQ(fa.add(scan("left", kT0 - 40'000), kT0 + 2, out), AddResult::out_of_order);
  EXPECT_EQ(fa.add(scan("middle", kT0), kT0 + 3, out), AddResult::unknown_scanner);
  EXPECT_EQ(out.size(), 1u);
}

TEST(FrameAssembler, SecondScanBeforeTheOtherReleasesTheFirst) {
  FrameAssembler fa({"left", "right"}, params());
  std::vector<Frame> out;
  fa.add(scan("left", kT0), kT0, out);
  fa.add(scan("right", kT0 + 10'000), kT0 + 10'000, out);
  fa.add(scan("left", kT0 + 40'000), kT0 + 40'000, out);
  fa.add(scan("left", kT0 + 80'000), kT0 + 80'000, out);   // right missed one
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[1].count(), 1);
  EXPECT_TRUE(out[1].scans[0].has_value());
}

TEST(FrameAssembler, WaitExpiresAndSilentScannerIsNotWaitedFor) {
  FrameAssembler fa({"left", "right"}, params());
  std::vector<Frame> out;
  fa.add(scan("right", kT0), kT0, out);
  fa.add(scan("left", kT0 + 1000), kT0 + 1000, out);
  ASSERT_EQ(out.size(), 1u);
  // right goes silent: the wait expires for each left scan until right is silent...
  fa.add(scan("left", kT0 + 41'000), kT0 + 41'000, out);
  fa.poll(kT0 + 60'000, out);
  EXPECT_EQ(out.size(), 1u);
  fa.poll(kT0 + 71'000, out);
  EXPECT_EQ(out.size(), 2u);
  EXPECT_FALSE(fa.silent(1, kT0 + 150'000));
  EXPECT_TRUE(fa.silent(1, kT0 + 201'000));
  // ... after which left scans are released at once.
  fa.add(scan("left", kT0 + 241'000), kT0 + 241'000, out);
  EXPECT_EQ(out.size(), 3u);
  EXPECT_NEAR(fa.age_s(1, kT0 + 241'000), 0.241, 1e-9);
}

// A 40 Hz and a 15 Hz scanner (a UST-10LX and a TiM571): most frames can hold
// a new scan of the fast one only. The slow one's newest scan is held in them
// for 1.5 of its periods (66.7 ms x 1.5 = 100 ms) after it arrived, then it
// counts as missing.
TEST(FrameAssembler, ASlowerScannersNewestScanIsHeldForOneAndAHalfOfItsPeriods) {
  FrameAssembler fa({"ust", "tim"}, params());
  std::vector<Frame> out;
  constexpr TimeUs kTim = 66'667;
  fa.add(scan("tim", kT0), kT0, out);
  fa.add(scan("ust", kT0 + 1'000), kT0 + 1'000, out);  // completes frame 0
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].count(), 2);
  EXPECT_EQ(out[0].held[0], nullptr);   // both new: nothing held
  EXPECT_EQ(out[0].held[1], nullptr);
  // The tim's period is not known after one scan: nothing can be held yet.
  fa.add(scan("ust", kT0 + 26'000), kT0 + 26'000, out);
  fa.add(scan("ust", kT0 + 51'000), kT0 + 51'000, out);  // releases the 26 ms frame
  ASSERT_EQ(out.size(), 2u);
  EXPECT_FALSE(out[1].covers(1));
  fa.add(scan("tim", kT0 + kTim), kT0 + kTim, out);      // joins the 51 ms ust scan: complete
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[2].count(), 2);
  // From now the tim's period is 66.7 ms: its scan of 66.7 ms is held until 166.7 ms.
  fa.add(scan("ust", kT0 + 76'000), kT0 + 76'000, out);
  fa.add(scan("ust", kT0 + 101'000), kT0 + 101'000, out);  // releases the 76 ms frame (ust only)
  ASSERT_EQ(out.size(), 4u);
  EXPECT_EQ(out[3].count(), 1);
  ASSERT_NE(out[3].held[1], nullptr);
  EXPECT_EQ(out[3].held[1]->stamp_us, kT0 + kTim);
  EXPECT_TRUE(out[3].covers(1));
  EXPECT_EQ(out[3].newest(1)->stamp_us, kT0 + kTim);
  EXPECT_EQ(out[3].held[0], nullptr);   // the ust has a new scan in it
  // The tim stops. At 151 ms (84 ms after its scan) it is still covered...
  fa.add(scan("ust", kT0 + 126'000), kT0 + 126'000, out);
  fa.add(scan("ust", kT0 + 151'000), kT0 + 151'000, out);
  ASSERT_EQ(out.size(), 6u);
  EXPECT_TRUE(out[5].covers(1));   // released at 151 ms: 84.3 ms <= 100 ms
  // ... at 176 ms (109 ms) it is missing.
  fa.add(scan("ust", kT0 + 176'000), kT0 + 176'000, out);
  ASSERT_EQ(out.size(), 7u);
  EXPECT_FALSE(out[6].covers(1));
  EXPECT_EQ(out[6].newest(1), nullptr);
}

TEST(FrameAssembler, AGapIsNotAPeriod) {
  // Scans 0.5 s apart (a gap longer than the silent timeout) give no period: nothing is held.
  FrameAssembler fa({"a", "b"}, params());
  std::vector<Frame> out;
  fa.add(scan("b", kT0), kT0, out);
  fa.add(scan("b", kT0 + 500'000), kT0 + 500'000, out);
  fa.add(scan("a", kT0 + 510'000), kT0 + 510'000, out);
  fa.add(scan("a", kT0 + 540'000), kT0 + 540'000, out);
  ASSERT_FALSE(out.empty());
  EXPECT_FALSE(out.back().covers(1));
}
