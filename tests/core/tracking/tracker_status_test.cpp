// The tracker's status policy, transition by transition. Two scanners (left,
// right), silent_timeout 0.2 s, fault_period 0.04 s; every text by hand from
// the rules in tracker_status.hpp. Times keep clear of the boundaries (us_to_s
// of an exact boundary is a floating-point coin toss).
#include "ssm/core/tracking/tracker_status.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <vector>

namespace ssm::core {
namespace {

constexpr TimeUs kT0 = 1'700'000'000'000'000;
constexpr double kNever = std::numeric_limits<double>::infinity();

struct Policy : ::testing::Test {
  TrackerStatusPolicy p{{"left", "right"}, {0.2, 0.04}};
  // Both scanners fresh and in the frame.
  std::vector<ScannerLiveness> both{{true, false, 0.01}, {true, false, 0.01}};
  // right not in the frame, not silent (it delivered 50 ms ago).
  std::vector<ScannerLiveness> right_missing{{true, false, 0.01}, {false, false, 0.05}};
  // right silent for 0.42 s.
  std::vector<ScannerLiveness> right_silent{{true, false, 0.01}, {false, true, 0.42}};
};

void expect(const StatusVerdict& v, TrackListStatus status, const std::string& text) {
  EXPECT_EQ(v.status, status) << v.text;
  EXPECT_EQ(v.text, text);
}

TEST_F(Policy, AFrameOfEveryScannerIsOk) {
  p.saw(kT0);
  expect(p.frame(both, kT0 + 1000), TrackListStatus::kOk, "ok");
  expect(p.health(both, kT0 + 2000), TrackListStatus::kOk, "ok");
  EXPECT_FALSE(p.degraded());
}

TEST_F(Policy, AScannerMissingFromTheFrameDegradesItUntilAFullFrame) {
  p.saw(kT0);
  expect(p.frame(right_missing, kT0 + 1000), TrackListStatus::kDegraded, "degraded: right missing from this frame");
  EXPECT_TRUE(p.degraded());
  // HEALTH: right is not silent, so the last frame's text.
  expect(p.health(right_missing, kT0 + 2000), TrackListStatus::kDegraded, "DEGRADED: right missing from this frame");
  expect(p.frame(both, kT0 + 41'000), TrackListStatus::kOk, "ok");
  expect(p.health(both, kT0 + 42'000), TrackListStatus::kOk, "ok");
}

TEST_F(Policy, ASilentScannerIsNamedWithItsSilenceAndHealthSaysItFirst) {
  p.saw(kT0);
  expect(p.frame(right_silent, kT0 + 1000), TrackListStatus::kDegraded,
         "degraded: right silent (no usable scan for 0.42 s)");
  std::vector<ScannerLiveness> never = right_silent;
  never[1].age_s = kNever;
  expect(p.frame(never, kT0 + 2000), TrackListStatus::kDegraded, "degraded: right silent (no usable scan for ever)");
  // HEALTH names the scanner silent now, before the last frame's text.
  std::vector<ScannerLiveness> left_silent_now{{false, true, 0.30}, {true, false, 0.01}};
  expect(p.health(left_silent_now, kT0 + 3000), TrackListStatus::kDegraded,
         "DEGRADED: left silent (no usable scan for 0.30 s)");
}

TEST_F(Policy, TheLastRejectionIsNamedWhileAtMostTheSilentTimeoutOld) {
  p.saw(kT0);
  p.scan(1, kT0, "1 NaN/inf");
  expect(p.frame(right_missing, kT0 + 199'000), TrackListStatus::kDegraded,
         "degraded: right missing from this frame, last scan rejected: 1 NaN/inf");
  expect(p.frame(right_missing, kT0 + 201'000), TrackListStatus::kDegraded, "degraded: right missing from this frame");
  // A good scan clears it.
  p.scan(1, kT0 + 202'000, "duplicate 5");
  p.scan(1, kT0 + 203'000);
  expect(p.frame(right_missing, kT0 + 204'000), TrackListStatus::kDegraded, "degraded: right missing from this frame");
}

TEST_F(Policy, AnInputFaultMakesEveryFrameFaultWithItsTextFirst) {
  p.saw(kT0);
  p.set_input_fault("rogue input on SCAN_left: 1 rejected");
  expect(p.frame(both, kT0 + 1000), TrackListStatus::kFault, "rogue input on SCAN_left: 1 rejected");
  expect(p.frame(right_missing, kT0 + 2000), TrackListStatus::kFault,
         "rogue input on SCAN_left: 1 rejected; degraded: right missing from this frame");
  expect(p.health(both, kT0 + 3000), TrackListStatus::kFault, "FAULT: rogue input on SCAN_left: 1 rejected");
  p.set_input_fault(std::nullopt);
  expect(p.frame(both, kT0 + 4000), TrackListStatus::kOk, "ok");
}

TEST_F(Policy, SilenceOfEveryScannerGivesFaultListsAtTheFaultPeriod) {
  p.saw(kT0);
  p.scan(0, kT0);  // the last usable scan
  std::vector<ScannerLiveness> all_silent{{false, true, 0.201}, {false, true, kNever}};
  EXPECT_FALSE(p.fault_list(all_silent, kT0 + 199'000));  // 0.199 s: not yet
  const auto first = p.fault_list(all_silent, kT0 + 201'000);
  ASSERT_TRUE(first);
  expect(*first, TrackListStatus::kFault,
         "no usable scan for 0.20 s; left silent (no usable scan for 0.20 s); right silent (no usable scan for ever)");
  EXPECT_FALSE(p.fault_list(all_silent, kT0 + 239'000));  // 38 ms after the last
  EXPECT_TRUE(p.fault_list(all_silent, kT0 + 242'000));   // 41 ms
  expect(p.health(all_silent, kT0 + 250'000), TrackListStatus::kFault, "FAULT: no usable scan for 0.25 s");
  // A usable scan ends the silence.
  p.scan(1, kT0 + 260'000);
  EXPECT_FALSE(p.fault_list(both, kT0 + 300'000));
  expect(p.health(both, kT0 + 300'000), TrackListStatus::kOk, "ok");
}

TEST_F(Policy, NoScanAtAllIsSilenceFromTheFirstPoll) {
  std::vector<ScannerLiveness> none{{false, true, kNever}, {false, true, kNever}};
  // Before anything was seen there is no silence clock: HEALTH names the silent scanners only.
  expect(p.health(none, kT0), TrackListStatus::kDegraded,
         "DEGRADED: left silent (no usable scan for ever); right silent (no usable scan for ever)");
  p.saw(kT0);
  EXPECT_FALSE(p.fault_list(none, kT0 + 150'000));
  const auto f = p.fault_list(none, kT0 + 250'000);
  ASSERT_TRUE(f);
  expect(*f, TrackListStatus::kFault,
         "no usable scan for 0.25 s; left silent (no usable scan for ever); right silent (no usable scan for ever)");
}

TEST_F(Policy, AnInputFaultWithoutFramesStillReachesTheConsumersAtTheFaultPeriod) {
  p.saw(kT0);
  p.scan(0, kT0);
  p.scan(1, kT0);
  // Without an input fault and with scans flowing nothing is due.
  EXPECT_FALSE(p.fault_list(both, kT0 + 100'000));
  p.set_input_fault("clock skew: sender 'scanner_left' on SCAN_left is 0.300 s ahead of this host (bound 0.050 s)");
  // At once: no list was published yet.
  const auto first = p.fault_list(both, kT0 + 101'000);
  ASSERT_TRUE(first);
  expect(*first, TrackListStatus::kFault,
         "clock skew: sender 'scanner_left' on SCAN_left is 0.300 s ahead of this host (bound 0.050 s)");
  // A frame's list counts as a list: the next FAULT list 40 ms after it.
  p.frame(both, kT0 + 150'000);
  EXPECT_FALSE(p.fault_list(both, kT0 + 189'000));
  EXPECT_TRUE(p.fault_list(both, kT0 + 191'000));
  // ... and never closer than the fault period to the last FAULT list.
  EXPECT_FALSE(p.fault_list(both, kT0 + 229'000));
  EXPECT_TRUE(p.fault_list(both, kT0 + 232'000));
}

}  // namespace
}  // namespace ssm::core
