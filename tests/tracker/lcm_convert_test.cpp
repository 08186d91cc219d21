#include "lcm_convert.hpp"

#include <gtest/gtest.h>

#include "ssm/core/cell/cell_config.hpp"

namespace ssm::tracker {
namespace {

TEST(LcmConvert, ScanMessageCarriesTheScanAndTheScannersLimitsAndComesBackUnchanged) {
  core::ScannerConfig s;
  s.id = "left";
  s.rate_hz = 25.0;
  s.range_min_m = 0.05;
  s.range_max_m = 20.0;
  core::Scan scan{"left", 1'700'000'000'123'456, -2.356, 0.004363, {1.5f, 0.0f, 7.25f}};

  const ssm::laser_scan_t m = to_scan_msg(scan, s, 42);
  EXPECT_EQ(m.utime, 1'700'000'000'123'456);
  EXPECT_EQ(m.device_utime, 1'700'000'000'123'456);
  EXPECT_EQ(m.scanner_id, "left");
  EXPECT_EQ(m.seq, 42);
  EXPECT_DOUBLE_EQ(m.range_min_m, 0.05);
  EXPECT_DOUBLE_EQ(m.range_max_m, 20.0);
  EXPECT_DOUBLE_EQ(m.scan_time_s, 0.04);   // 1 / 25 Hz
  EXPECT_EQ(m.nranges, 3);
  EXPECT_EQ(m.nintensities, 0);

  const core::Scan back = to_scan(m);
  EXPECT_EQ(back.scanner_id, scan.scanner_id);
  EXPECT_EQ(back.stamp_us, scan.stamp_us);
  EXPECT_DOUBLE_EQ(back.angle_min_rad, scan.angle_min_rad);
  EXPECT_DOUBLE_EQ(back.angle_increment_rad, scan.angle_increment_rad);
  EXPECT_EQ(back.ranges_m, scan.ranges_m);
}

}  // namespace
}  // namespace ssm::tracker
