// CoLa-A through the protocol-neutral interfaces: the driver's ScannerLink
// against the simulator's ScannerEmulator, and each against hand-written bytes.
#include "ssm/core/devices/cola_a_link.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "ssm/core/devices/cola_a.hpp"

#include "devices/link_test_util.hpp"

namespace ssm::core {
namespace {

using ssm::test::drain;

// 5 beams, 0.25 deg apart, from -0.5 deg in the scanner frame, 25 Hz.
EmulatedGeometry geometry() {
  const double step = 0.25 * std::numbers::pi / 180.0;
  return {-2 * step, step, 5, 25.0, 0.05, 20.0, 0x51A123u};
}

TEST(ColaALink, AsksForScansOnConnectAndStopsOnRequest) {
  auto link = make_cola_a_link();
  EXPECT_EQ(link->protocol(), ScanProtocol::kColaA);
  EXPECT_EQ(link->start(), std::vector<std::string>{"\x02sEN LMDscandata 1\x03"});
  EXPECT_EQ(link->stop_request(), "\x02sEN LMDscandata 0\x03");
  EXPECT_EQ(link->device_clock_range_us(), std::int64_t{1} << 32);
}

TEST(ColaALink, AnswersAreTextAndARefusalIsADeviceError) {
  auto link = make_cola_a_link();
  link->feed("\x02sEA LMDscandata 1\x03\x02sFA 5\x03");
  const auto evs = drain(*link);
  ASSERT_EQ(evs.size(), 2u);
  EXPECT_EQ(std::get<LinkAnswer>(evs[0]).text, "sEA LMDscandata 1");
  EXPECT_FALSE(std::get<LinkAnswer>(evs[0]).device_error);
  EXPECT_TRUE(std::get<LinkAnswer>(evs[1]).device_error);
  EXPECT_EQ(link->counters().device_errors, 1u);
  EXPECT_EQ(link->counters().other, 2u);
}

TEST(ColaALink, AMalformedTelegramIsALinkErrorAndCounted) {
  auto link = make_cola_a_link();
  // Says 3 DIST1 values, has 2.
  link->feed("\x02sSN LMDscandata 1 1 1 0 0 5 5 3E8 7D0 0 0 0 0 0 9C4 168 0 1 "
             "DIST1 3F800000 00000000 FFF92230 9C4 3 3E8 7D0 0 0 0 0 0\x03");
  const auto evs = drain(*link);
  ASSERT_EQ(evs.size(), 1u);
  EXPECT_TRUE(std::holds_alternative<LinkError>(evs[0]));
  EXPECT_EQ(link->counters().malformed, 1u);
  EXPECT_EQ(link->counters().scans, 0u);
}

TEST(ColaAEmulator, StreamsOnlyAfterTheRequestAndRefusesWhatItDoesNotKnow) {
  auto emu = make_cola_a_emulator(geometry());
  EmulatedScan scan{7, 1'000'000, 1'200'000, {1.0, 2.0, 0.0, 3.0, 4.0}, {200, 190, 0, 180, 170}};
  EXPECT_FALSE(emu->streaming());
  EXPECT_TRUE(emu->scan_bytes(scan).empty());
  EXPECT_EQ(emu->on_bytes("\x02sMN SetAccessMode 3 F4724744\x03"), "\x02sFA 1\x03");
  EXPECT_EQ(emu->bad_requests(), 1u);
  EXPECT_EQ(emu->on_bytes("\x02sEN LMDscandata 1\x03"), "\x02sEA LMDscandata 1\x03");
  EXPECT_TRUE(emu->streaming());
  EXPECT_FALSE(emu->scan_bytes(scan).empty());
  EXPECT_EQ(emu->on_bytes("\x02sEN LMDscandata 0\x03"), "\x02sEA LMDscandata 0\x03");
  EXPECT_FALSE(emu->streaming());
}

TEST(ColaALinkAndEmulator, AScanRoundTripsWithinAMillimetre) {
  auto link = make_cola_a_link();
  auto emu = make_cola_a_emulator(geometry());
  for (const auto& request : link->start()) link->feed(emu->on_bytes(request));
  // The device clock is 32 bits: 2^32 + 5 us is sent as 5 us.
  const std::uint64_t t_us = (std::uint64_t{1} << 32) + 5;
  EmulatedScan scan{7, t_us, t_us + 200'000, {1.0004, 2.0, 0.0, 3.0, 4.5}, {200, 190, 0, 180, 170}};
  link->feed(emu->scan_bytes(scan));
  const auto evs = drain(*link);
  ASSERT_EQ(evs.size(), 2u);  // the sEA answer, then the scan
  const auto& s = std::get<DeviceScan>(evs[1]);
  EXPECT_EQ(s.scan_counter, 7u);
  EXPECT_EQ(s.device_scan_us, 5);
  EXPECT_EQ(s.device_transmission_us, 200'005);
  EXPECT_NEAR(s.angle_min_rad, geometry().angle_min_rad, 1e-6);
  EXPECT_NEAR(s.angle_increment_rad, geometry().resolution_rad, 1e-6);
  EXPECT_NEAR(s.scan_time_s, 0.04, 1e-12);
  const std::vector<double> expected{1.0004, 2.0, 0.0, 3.0, 4.5};
  ASSERT_EQ(s.ranges_m.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_NEAR(s.ranges_m[i], expected[i], 1e-3) << i;
  ASSERT_EQ(s.intensities.size(), 5u);
  EXPECT_FLOAT_EQ(s.intensities[3], 180.0f);
}

}  // namespace
}  // namespace ssm::core
