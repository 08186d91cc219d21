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
