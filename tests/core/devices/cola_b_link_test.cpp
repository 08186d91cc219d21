// CoLa-B through the protocol-neutral interfaces: the driver's ScannerLink
// against recorded device bytes (tests/data/devices/sick/) and every
// malformed kind, and against the simulator's ScannerEmulator.
#include "ssm/core/devices/cola_b_link.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "devices/cola_b_fixtures.hpp"

#include "ssm/core/devices/cola_b.hpp"

#include "devices/link_test_util.hpp"

namespace ssm::core {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

using test::recorded_frames;
using test::payload_of;

using ssm::test::drain;

template <typename T>
int count_of(const std::vector<LinkEvent>& evs) {
  int n = 0;
  for (const auto& e : evs) n += std::holds_alternative<T>(e);
  return n;
}

// A TiM571: 811 beams of 1/3 deg from -135 deg, 15 Hz.
EmulatedGeometry tim571() { return {-135.0 * kDeg, kDeg / 3.0, 811, 15.0, 0.05, 25.0, 0x1234567u}; }

// A scan of `beams` ranges of 1000 + seq mm, framed.
std::string scan_frame(std::uint32_t seq, std::size_t beams = 811) {
  cola::ScanTelegram t;
  t.telegram_counter = t.scan_counter = seq;
  t.time_since_startup_us = 1000 * seq;
  t.scan_frequency = 1500;
  t.channels16.push_back({"DIST1", 1.0f, 0.0f, -450000, 3333, std::vector<std::uint32_t>(beams, 1000 + seq)});
  return colab::frame(colab::encode_scan(t));
}

TEST(ColaBLink, AsksForScansOnConnectAndStopsOnRequest) {
  auto link = make_cola_b_link();
  EXPECT_EQ(link->protocol(), ScanProtocol::kColaB);
  const auto lms111 = recorded_frames("lms111_cola_b.hex");
  EXPECT_EQ(link->start(), std::vector<std::string>{lms111[2]});  // SOPAS's own sEN LMDscandata 1
  EXPECT_EQ(link->stop_request(), std::string("\x02\x02\x02\x02\x00\x00\x00\x11sEN LMDscandata \x00\x32", 26));
  EXPECT_EQ(link->device_clock_range_us(), std::int64_t{1} << 32);
}

TEST(ColaBLink, RecordedAnswersAndARefusal) {
  auto link = make_cola_b_link();
  const auto lms111 = recorded_frames("lms111_cola_b.hex");
  const auto lms511 = recorded_frames("lms511_cola_b.hex");
  link->feed(lms111[3] + lms111[5] + lms511[0]);  // sEA LMDscandata, sAN Run, sFA
  const auto evs = drain(*link);
  ASSERT_EQ(evs.size(), 3u);
  EXPECT_EQ(std::get<LinkAnswer>(evs[0]).text, "sEA LMDscandata 01");
  EXPECT_FALSE(std::get<LinkAnswer>(evs[0]).device_error);
  EXPECT_EQ(std::get<LinkAnswer>(evs[1]).text, "sAN Run 01");
  EXPECT_EQ(std::get<LinkAnswer>(evs[2]).text, "sFA 0003");
  EXPECT_TRUE(std::get<LinkAnswer>(evs[2]).device_error);
  const LinkCounters c = link->counters();
  EXPECT_EQ(c.telegrams, 3u);
  EXPECT_EQ(c.other, 3u);
  EXPECT_EQ(c.device_errors, 1u);
  EXPECT_EQ(c.malformed, 0u);
}

TEST(ColaBLink, RecordedTim781ScansByteByByte) {
  auto link = make_cola_b_link();
  const auto tim = recorded_frames("tim781_cola_b.hex");
  std::vector<LinkEvent> evs;
  for (const std::string& f : tim)
    for (const char c : f) {
      link->feed(std::string_view(&c, 1));
      for (auto& e : drain(*link)) evs.push_back(std::move(e));
    }
  ASSERT_EQ(evs.size(), 2u);
  const auto& a = std::get<DeviceScan>(evs[0]);
  const auto& b = std::get<DeviceScan>(evs[1]);
  EXPECT_EQ(a.scan_counter, 39236u);
  EXPECT_EQ(b.scan_counter, 39237u);
  EXPECT_EQ(a.ranges_m.size(), 811u);
  EXPECT_EQ(a.intensities.size(), 811u);
  EXPECT_EQ(b.device_scan_us, 0xC0DDC307);
  EXPECT_EQ(link->counters().scans, 2u);
}

TEST(ColaBLink, EveryMalformedKindIsCountedAndNeverAScan) {
  auto link = make_cola_b_link();
  std::string bad_sum = scan_frame(1);
  bad_sum.back() ^= 0x20;
  std::string short_len = scan_frame(2);
  short_len[7] = static_cast<char>(static_cast<std::uint8_t>(short_len[7]) - 10);
  const std::string oversized("\x02\x02\x02\x02\x00\x10\x00\x00", 8);  // 1 MiB
  link->feed(scan_frame(0) + "garbage" + bad_sum + scan_frame(3) + short_len + scan_frame(4) + oversized +
             scan_frame(5) + scan_frame(6, 700));
  // A lying count: says 811, carries 700 (re-framed, so the checksum is right).
  std::string lying = payload_of(scan_frame(7));
  lying.erase(lying.size() - 12 - 2 * 111, 2 * 111);
  link->feed(colab::frame(lying) + scan_frame(8));
  const auto evs = drain(*link);
  std::vector<std::uint32_t> seqs;
  for (const auto& e : evs)
    if (const auto* s = std::get_if<DeviceScan>(&e)) seqs.push_back(s->scan_counter);
  EXPECT_EQ(seqs, (std::vector<std::uint32_t>{0, 3, 4, 5, 6, 8}));  // 6 has 700 beams and says so: valid
  EXPECT_EQ(count_of<LinkError>(evs), 4);  // checksum, short length, oversized, lying count
  const LinkCounters c = link->counters();
  EXPECT_EQ(c.malformed, 4u);
  EXPECT_EQ(c.scans, 6u);
  EXPECT_GE(c.garbage_bytes, 7u);
}

TEST(ColaBLink, AFrameCutByADisconnectIsDroppedWithoutCounting) {
  auto link = make_cola_b_link();
  const std::string f = scan_frame(9);
  link->feed(f.substr(0, f.size() / 2));
  EXPECT_TRUE(drain(*link).empty());
  link->start();  // reconnected
  link->feed(f);
  const auto evs = drain(*link);
  ASSERT_EQ(evs.size(), 1u);
  EXPECT_EQ(std::get<DeviceScan>(evs[0]).scan_counter, 9u);
  EXPECT_EQ(link->counters().malformed, 0u);
  EXPECT_EQ(link->counters().garbage_bytes, 0u);
}

TEST(ColaBLink, MultiEchoUsesTheFirstAndCountsTheOthers) {
  cola::ScanTelegram t;
  t.scan_frequency = 2500;
  for (const char* name : {"DIST1", "DIST2", "DIST3"})
    t.channels16.push_back({name, 1.0f, 0.0f, -450000, 2500, {1000, 2000}});
  t.channels16[1].values = {1500, 2500};
  auto link = make_cola_b_link();
  link->feed(colab::frame(colab::encode_scan(t)));
  const auto evs = drain(*link);
  ASSERT_EQ(evs.size(), 1u);
  const auto& s = std::get<DeviceScan>(evs[0]);
  EXPECT_FLOAT_EQ(s.ranges_m[0], 1.0f);
  EXPECT_EQ(s.extra_echoes, 2u);
  EXPECT_EQ(link->counters().extra_echoes, 2u);
}

std::vector<colab::Message> answers(const std::string& bytes) {
  colab::Framer f;
  f.feed(bytes);
  std::vector<colab::Message> out;
  while (auto ev = f.next()) out.push_back(std::get<colab::Message>(colab::parse_payload(std::get<std::string>(*ev))));
  return out;
}

TEST(ColaBEmulator, AnswersWhatItKnowsAndRefusesTheRest) {
  auto emu = make_cola_b_emulator(tim571());
  EXPECT_FALSE(emu->streaming());
  EXPECT_TRUE(emu->scan_bytes({}).empty());
  const auto a = answers(emu->on_bytes(colab::frame(colab::set_access_mode_request(3, 0xF4724744u)) +
                                       colab::frame(colab::run_request()) + colab::frame(colab::device_state_request()) +
                                       colab::frame(colab::scan_config_request()) +
                                       colab::frame("sRN FirmwareVersion") + "noise"));
  ASSERT_EQ(a.size(), 5u);
  EXPECT_EQ(a[0].text(), "sAN SetAccessMode 01");
  EXPECT_EQ(a[1].text(), "sAN Run 01");
  EXPECT_EQ(a[2].text(), "sRA SCdevicestate 01");
  ASSERT_EQ(a[3].name, "LMPscancfg");
  const auto cfg = colab::parse_scan_config(a[3].args);
  ASSERT_TRUE(std::holds_alternative<colab::ScanConfig>(cfg));
  const auto& c = std::get<colab::ScanConfig>(cfg);
  EXPECT_EQ(c.scan_frequency, 1500u);
  ASSERT_EQ(c.sectors.size(), 1u);
  EXPECT_EQ(c.sectors[0].resolution, 3333u);
  EXPECT_EQ(c.sectors[0].start_angle, -450000);
  EXPECT_EQ(c.sectors[0].stop_angle, 2250000);  // +135 deg frame = 225 deg SICK
  EXPECT_EQ(colab::error_code(a[4]), 3);
  EXPECT_EQ(emu->bad_requests(), 1u);
  // The driver's own start request turns the stream on, its stop request off.
  auto link = make_cola_b_link();
  EXPECT_EQ(answers(emu->on_bytes(link->start()[0]))[0].text(), "sEA LMDscandata 01");
  EXPECT_TRUE(emu->streaming());
  EXPECT_EQ(answers(emu->on_bytes(link->stop_request()))[0].text(), "sEA LMDscandata 00");
  EXPECT_FALSE(emu->streaming());
}

TEST(ColaBEmulator, RoundTripThroughTheLinkWithin1mm) {
  auto emu = make_cola_b_emulator(tim571());
  auto link = make_cola_b_link();
  emu->on_bytes(link->start()[0]);
  EmulatedScan s;
  s.counter = 42;
  s.device_scan_us = (std::uint64_t{1} << 32) + 5000;  // past the 32-bit wrap
  s.device_transmission_us = s.device_scan_us + 1500;
  for (int i = 0; i < 811; ++i) {
    s.ranges_m.push_back(i % 50 == 0 ? 0.0 : 0.05 + 0.0301 * i);
    s.intensities.push_back(static_cast<float>(i % 200));
  }
  link->feed(emu->scan_bytes(s));
  const auto evs = drain(*link);
  ASSERT_EQ(evs.size(), 1u);
  const auto& d = std::get<DeviceScan>(evs[0]);
  EXPECT_EQ(d.scan_counter, 42u);
  EXPECT_EQ(d.device_scan_us, 5000);
  EXPECT_EQ(d.device_transmission_us, 6500);
  EXPECT_NEAR(d.angle_min_rad, -135.0 * kDeg, 1e-12);
  EXPECT_NEAR(d.angle_increment_rad, 0.3333 * kDeg, 1e-12);
  EXPECT_NEAR(d.scan_time_s, 1.0 / 15.0, 1e-12);
  ASSERT_EQ(d.ranges_m.size(), 811u);
  ASSERT_EQ(d.intensities.size(), 811u);
  for (int i = 0; i < 811; ++i) {
    EXPECT_NEAR(d.ranges_m[i], s.ranges_m[i], 0.001) << i;
    EXPECT_FLOAT_EQ(d.intensities[i], s.intensities[i]) << i;
  }
  EXPECT_EQ(link->counters().malformed, 0u);
}

}  // namespace
}  // namespace ssm::core
