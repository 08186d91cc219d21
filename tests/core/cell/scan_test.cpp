#include "ssm/core/cell/scan.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "ssm/core/cell/scan_points.hpp"
#include "cell/tracker_test_cell.hpp"

using namespace ssm::core;

namespace {
Scan good(const ScannerConfig& s) {
  return {s.id, 1, s.angle_min_rad(), s.resolution_rad, std::vector<float>(s.beam_count(), 2.0f)};
}
}  // namespace

TEST(ScanCheck, AcceptsAScanMatchingTheScanner) {
  const auto cell = ssm::test::nist_cell();
  EXPECT_EQ(cell.scanners[0].beam_count(), 1081);
  EXPECT_TRUE(check_scan(good(cell.scanners[0]), cell.scanners[0]).ok);
}

TEST(ScanCheck, RejectsBadRangesAndSaysWhere) {
  const auto s = ssm::test::nist_cell().scanners[0];
  Scan scan = good(s);
  scan.ranges_m[17] = std::nanf("");
  auto c = check_scan(scan, s);
  EXPECT_FALSE(c.ok);
  EXPECT_NE(c.reason.find("1 NaN/inf"), std::string::npos) << c.reason;
  EXPECT_NE(c.reason.find("beam 17"), std::string::npos) << c.reason;
  scan = good(s);
  scan.ranges_m[3] = -1.0f;
  EXPECT_NE(check_scan(scan, s).reason.find("1 negative"), std::string::npos);
  scan = good(s);
  scan.ranges_m[5] = 1e6f;   // absurd: far above 1.5 * 20 m
  EXPECT_FALSE(check_scan(scan, s).ok);
  scan = good(s);
  scan.ranges_m[5] = 25.0f;  // above range_max but plausible: usable, read as no echo
  EXPECT_TRUE(check_scan(scan, s).ok);
  EXPECT_FALSE(is_echo(25.0f, s));
}

TEST(ScanCheck, RejectsWrongBeamCountAndAngles) {
  const auto s = ssm::test::nist_cell().scanners[0];
  Scan scan = good(s);
  scan.ranges_m.resize(541);
  auto c = check_scan(scan, s);
  EXPECT_FALSE(c.ok);
  EXPECT_NE(c.reason.find("541 beams, configured 1081"), std::string::npos) << c.reason;
  scan = good(s);
  scan.angle_increment_rad *= 2;
  EXPECT_FALSE(check_scan(scan, s).ok);
}

TEST(ScanPoints, BeamsLandInTheRobotFrame) {
  const auto cell = ssm::test::nist_cell();
  const ScanProjector right(cell.scanners[1]);   // at (2.3, 0) facing -x
  const int mid = right.beam_count() / 2;        // bearing 0 in the scanner frame
  const Point2 p = right.point(mid, 1.0);
  EXPECT_NEAR(p.x_m, 1.3, 1e-9);
  EXPECT_NEAR(p.y_m, 0.0, 1e-9);
  EXPECT_EQ(right.beam_towards({0.0, 0.0}), mid);
  EXPECT_EQ(right.beam_towards({3.0, 0.0}), -1);   // behind it: outside the 270 deg FOV
}
