#include "lcm_convert.hpp"

#include <gtest/gtest.h>

#include "ssm/core/cell/cell_config.hpp"
#include "ssm/health_t.hpp"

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

TEST(LcmConvert, TheCoreStatusBecomesTheListsStatusAndTheHealthLevel) {
  EXPECT_EQ(to_lcm(core::TrackListStatus::kOk), ssm::track_list_t::STATUS_OK);
  EXPECT_EQ(to_lcm(core::TrackListStatus::kDegraded), ssm::track_list_t::STATUS_DEGRADED);
  EXPECT_EQ(to_lcm(core::TrackListStatus::kFault), ssm::track_list_t::STATUS_FAULT);
  EXPECT_EQ(to_health_level(core::TrackListStatus::kOk), ssm::health_t::LEVEL_OK);
  EXPECT_EQ(to_health_level(core::TrackListStatus::kDegraded), ssm::health_t::LEVEL_WARN);
  EXPECT_EQ(to_health_level(core::TrackListStatus::kFault), ssm::health_t::LEVEL_ERROR);
}

TEST(LcmConvert, AFaultListWithoutAFrameCarriesTheHeaderOnly) {
  const ssm::track_list_t m =
      to_track_list({1'700'000'000'000'000, "legs", 12, {core::TrackListStatus::kFault, "no usable scan for 0.25 s"}},
                    nullptr, {});
  EXPECT_EQ(m.utime, 1'700'000'000'000'000);
  EXPECT_EQ(m.tracker_name, "legs");
  EXPECT_EQ(m.seq, 12);
  EXPECT_EQ(m.status, ssm::track_list_t::STATUS_FAULT);
  EXPECT_EQ(m.status_text, "no usable scan for 0.25 s");
  EXPECT_EQ(m.nscans, 0);
  EXPECT_EQ(m.ntracks, 0);
}

}  // namespace
}  // namespace ssm::tracker
