#include "ssm/core/cell/scan.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "ssm/core/cell/scan_points.hpp"
#include "ssm/core/devices/scanner_emulator.hpp"
#include "ssm/core/devices/scanner_link.hpp"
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
  c = check_scan(scan, s);
  EXPECT_FALSE(c.ok);
  EXPECT_NE(c.reason.find("angles differ: increment 0.5 deg, configured 0.25 deg"), std::string::npos) << c.reason;
}

namespace {
// The geometry of a public Hokuyo URG recording whose scans a symmetric cell
// entry refused: beam 0 at -34.5 deg, 245 beams in URG-04LX steps of
// 360/1024 = 0.3515625 deg, so the last beam is at -34.5 + 244 x 0.3515625 =
// +51.28125 deg (the recording's "+51.3").
constexpr double kStartDeg = -34.5, kStepDeg = 0.3515625, kEndDeg = 51.28125;
constexpr int kBeams = 245;

ScannerConfig read_one(const std::string& range_keys) {
  ssm::config::Errors errors;
  const YAML::Node root = YAML::Load("scanners:\n  - {id: urg, x: 0, y: 0, yaw_deg: 0, " + range_keys +
                                     ", resolution_deg: 0.3515625, rate_hz: 10, range_max_m: 5.6, noise_m: 0.03,"
                                     " port: 10940}\n");
  const CellConfig cell = read_cell(ssm::config::Reader(root, "cell", errors));
  EXPECT_TRUE(errors.empty()) << errors.to_string();
  return cell.scanners.at(0);
}

Scan recorded_scan() {
  return {"urg", 1, deg_to_rad(kStartDeg), deg_to_rad(kStepDeg), std::vector<float>(kBeams, 2.0f)};
}
}  // namespace

TEST(ScanCheck, AnAsymmetricRangeAcceptsTheRecordingsScans) {
  const ScannerConfig s = read_one("start_deg: -34.5, end_deg: 51.28125");
  EXPECT_EQ(s.beam_count(), kBeams);
  EXPECT_NEAR(s.bearing_rad(kBeams - 1), deg_to_rad(kEndDeg), 1e-12);
  const ScanCheck c = check_scan(recorded_scan(), s);
  EXPECT_TRUE(c.ok) << c.reason;
}

TEST(ScanCheck, ASymmetricEntryRefusesThemNamingTheStartAngle) {
  // The same extent (85.78125 deg, 245 beams), centred: beam 0 at -42.890625 deg.
  const ScannerConfig s = read_one("fov_deg: 85.78125");
  ASSERT_EQ(s.beam_count(), kBeams);
  const ScanCheck c = check_scan(recorded_scan(), s);
  EXPECT_FALSE(c.ok);
  EXPECT_EQ(c.reason, "scanner 'urg': angles differ: start angle (beam 0) -34.5 deg, configured -42.890625 deg");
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

namespace {
// One scan of `s` through the simulator's CoLa-A emulation and the driver's
// link, as core::Scan: what the tracker checks against the cell.
Scan through_cola_a(const ScannerConfig& s) {
  const EmulatedGeometry g{s.angle_min_rad(), s.resolution_rad, s.beam_count(), s.rate_hz, s.range_min_m,
                           s.range_max_m, 1};
  auto device = make_scanner_emulator(ScanProtocol::kColaA, g);
  auto link = make_scanner_link(ScanProtocol::kColaA);
  for (const auto& request : link->start()) link->feed(device->on_bytes(request));
  EmulatedScan e;
  e.ranges_m.assign(s.beam_count(), 2.0);
  e.intensities.assign(s.beam_count(), 100.0f);
  link->feed(device->scan_bytes(e));
  while (auto ev = link->next())
    if (const auto* d = std::get_if<DeviceScan>(&*ev)) return {s.id, 1, d->angle_min_rad, d->angle_increment_rad, d->ranges_m};
  ADD_FAILURE() << "no scan";
  return {};
}
}  // namespace

// A cropped LMS1xx (-30 .. +100 deg at 0.25 deg: whole CoLa steps of
// 1/10000 deg) in the simulator reaches the tracker's check intact.
TEST(ScanCheck, AnAsymmetricRangeSurvivesTheSimulatorAndTheDriverLink) {
  ssm::config::Errors errors;
  const YAML::Node root = YAML::Load(
      "scanners:\n  - {id: lms, x: 0, y: 0, yaw_deg: 0, start_deg: -30, end_deg: 100, resolution_deg: 0.25,"
      " rate_hz: 25, range_max_m: 20, noise_m: 0, port: 2111}\n");
  const ScannerConfig s = read_cell(ssm::config::Reader(root, "cell", errors)).scanners.at(0);
  ASSERT_TRUE(errors.empty()) << errors.to_string();
  const Scan scan = through_cola_a(s);
  ASSERT_EQ(scan.ranges_m.size(), 521u);  // 130 / 0.25 + 1
  EXPECT_NEAR(scan.angle_min_rad, deg_to_rad(-30.0), 1e-9);
  const ScanCheck c = check_scan(scan, s);
  EXPECT_TRUE(c.ok) << c.reason;
}
