#include "ssm/core/devices/scip2_link.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "devices/session_test_util.hpp"
#include "ssm/core/base/device_clock.hpp"
#include "ssm/core/devices/scanner_session.hpp"
#include "ssm/core/devices/scip2.hpp"

#include "devices/link_test_util.hpp"

namespace ssm::core {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// The UST-10LX as the simulator describes it: 270 deg at 0.25 deg, 40 Hz, 0.02..30 m.
EmulatedGeometry ust10lx() {
  EmulatedGeometry g;
  g.angle_min_rad = -135.0 * kDeg;
  g.resolution_rad = 0.25 * kDeg;
  g.beam_count = 1081;
  g.rate_hz = 40.0;
  g.range_min_m = 0.02;
  g.range_max_m = 30.0;
  g.serial = 1234;
  return g;
}

// Beam i at 1 + i mm (so 0..18 are below DMIN), measured at device_scan_us.
EmulatedScan scan_at(std::uint64_t device_scan_us, int beams = 1081) {
  EmulatedScan s;
  s.device_scan_us = device_scan_us;
  s.device_transmission_us = device_scan_us + 18'750;
  for (int i = 0; i < beams; ++i) {
    s.ranges_m.push_back((1 + i) * 1e-3);
    s.intensities.push_back(static_cast<float>(100 + i));
  }
  return s;
}

using ssm::test::drain;
template <typename T>
std::vector<T> of(const std::vector<LinkEvent>& evs) {
  return test::actions_of<T>(evs);
}

// The driver's requests answered by the emulator until the stream runs.
struct Connected {
  std::unique_ptr<ScannerLink> link;
  std::unique_ptr<ScannerEmulator> device;
  std::vector<LinkEvent> handshake;
};
Connected connect(bool intensities = false) {
  Connected c{make_scip2_link(intensities), make_scip2_emulator(ust10lx()), {}};
  for (const std::string& r : c.link->start()) c.link->feed(c.device->on_bytes(r));
  c.handshake = drain(*c.link);
  for (const LinkSend& s : of<LinkSend>(c.handshake)) c.link->feed(c.device->on_bytes(s.bytes));
  for (auto& ev : drain(*c.link)) c.handshake.push_back(std::move(ev));
  return c;
}

TEST(Scip2Emulator, DescribesAUst10lxFromTheGeometry) {
  auto dev = make_scip2_emulator(ust10lx());
  // Each value line's checksum over "KEY:VALUE", hand-added: e.g. "AMIN:0" = 399 -> 15 -> '?'.
  EXPECT_EQ(dev->on_bytes("PP\n"),
            "PP\n00P\n" + scip2::parameter_line("MODL", "UST-10LX") + "\nDMIN:20;" + scip2::checksum("DMIN:20") +
                "\nDMAX:30000;" + scip2::checksum("DMAX:30000") + "\nARES:1440;" + scip2::checksum("ARES:1440") +
                "\nAMIN:0;?\nAMAX:1080;" + scip2::checksum("AMAX:1080") + "\nAFRT:540;" +
                scip2::checksum("AFRT:540") + "\nSCAN:2400;" + scip2::checksum("SCAN:2400") + "\n\n");
  // A UTM-30LX-EW has the same values for these keys: the same checksums (scip2_test.cpp).
  EXPECT_EQ(scip2::parameter_line("ARES", "1440"), "ARES:1440;^");
  EXPECT_EQ(scip2::parameter_line("AMAX", "1080"), "AMAX:1080;Z");
  EXPECT_EQ(scip2::parameter_line("AFRT", "540"), "AFRT:540;0");
  EXPECT_EQ(scip2::parameter_line("SCAN", "2400"), "SCAN:2400;U");
  EXPECT_EQ(dev->on_bytes("BM\n"), "BM\n00P\n\n");
  EXPECT_EQ(dev->on_bytes("BM\n"), "BM\n02R\n\n");  // already on: '0' + '2' = 98 -> 34 -> 'R'
  EXPECT_EQ(dev->on_bytes("QT\n"), "QT\n00P\n\n");
  EXPECT_EQ(dev->bad_requests(), 0u);
  EXPECT_EQ(dev->on_bytes("XX\n"), "XX\n0Ee\n\n");  // 48 + 69 = 117 -> 53 -> 'e'
  EXPECT_EQ(dev->on_bytes("MD0000200001000\n"), "MD0000200001000\n04T\n\n");  // end beyond AMAX
  EXPECT_EQ(dev->bad_requests(), 2u);
  EXPECT_FALSE(dev->streaming());
}

TEST(Scip2Emulator, TimeSyncAnswersTheDeviceClock) {
  auto dev = make_scip2_emulator(ust10lx());
  EXPECT_EQ(dev->on_bytes("TM1\n"), "TM1\n04T\n\n");  // not in time-adjust mode: '0' + '4' = 100 -> 36 -> 'T'
  EXPECT_EQ(dev->on_bytes("TM2\n"), "TM2\n03S\n\n");  // already out: 99 -> 35 -> 'S'
  EXPECT_EQ(dev->bad_requests(), 1u);
  dev->scan_bytes(scan_at(5'000'000));                // device time 5018.75 ms at its transmission
  EXPECT_EQ(dev->on_bytes("TM0\nTM1\nTM2\n"),
            "TM0\n00P\n\nTM1\n00P\n" + scip2::with_checksum("01>J") + "\n\nTM2\n00P\n\n");
  EXPECT_EQ(dev->on_bytes("TM0\nTM0\n"), "TM0\n00P\n\nTM0\n02R\n\n");  // already in
  EXPECT_EQ(scip2::decode_chars("01>J"), 5018u);  // 1 << 12 | 14 << 6 | 26 = 4096 + 896 + 26
}

TEST(Scip2Emulator, HonoursScanCountStartEndAndCluster) {
  auto dev = make_scip2_emulator(ust10lx());
  EXPECT_EQ(dev->on_bytes("MD0010001903002\n"), "MD0010001903002\n00P\n\n");
  ASSERT_TRUE(dev->streaming());
  // Steps 10..19 in clusters of 3: {10,11,12} {13,14,15} {16,17,18} {19}: the nearest of each, 11, 14, 17, 20 mm.
  const std::string first = dev->scan_bytes(scan_at(1'000'000));
  std::string data;
  for (const std::uint32_t mm : {11u, 14u, 17u, 20u}) scip2::encode_chars(mm, 3, data);
  std::string stamp;
  scip2::encode_chars(1000, 4, stamp);
  EXPECT_EQ(first, "MD0010001903001\n99b\n" + scip2::with_checksum(stamp) + "\n" + scip2::with_checksum(data) + "\n\n");
  EXPECT_TRUE(dev->streaming());
  EXPECT_EQ(dev->scan_bytes(scan_at(1'025'000)).substr(0, 16), "MD0010001903000\n");
  EXPECT_FALSE(dev->streaming()) << "two scans asked for, two sent";
  EXPECT_EQ(dev->scan_bytes(scan_at(1'050'000)), "");
}

TEST(Scip2Link, HandshakeAsksForTheWholeFieldOnceThePpAnswerIsIn) {
  auto link = make_scip2_link();
  EXPECT_EQ(link->start(), (std::vector<std::string>{"QT\n", "VV\n", "PP\n"}));
  EXPECT_EQ(link->stop_request(), "QT\n");
  EXPECT_EQ(link->device_clock_range_us(), DeviceClockUnwrapper::kRange24MsUs);
  auto dev = make_scip2_emulator(ust10lx());
  link->feed(dev->on_bytes("QT\nVV\n"));
  auto evs = drain(*link);
  EXPECT_TRUE(of<LinkSend>(evs).empty()) << "nothing to ask before the parameters";
  ASSERT_EQ(of<LinkAnswer>(evs).size(), 2u);
  link->feed(dev->on_bytes("PP\n"));
  evs = drain(*link);
  ASSERT_EQ(of<LinkSend>(evs).size(), 1u);
  EXPECT_EQ(of<LinkSend>(evs)[0].bytes, "MD0000108001000\n");
  EXPECT_EQ(of<LinkAnswer>(evs).at(0).text, "PP: UST-10LX, steps 0..1080 front 540 of 1440, 20..30000 mm, 2400 rpm");
  EXPECT_EQ(make_scip2_link(true)->start().size(), 3u);
}

TEST(Scip2Link, DecodesAScanIntoTheDeviceGeometry) {
  Connected c = connect();
  EXPECT_TRUE(c.device->streaming());
  c.link->feed(c.device->scan_bytes(scan_at(7'000'000)));
  const auto evs = drain(*c.link);
  const auto scans = of<DeviceScan>(evs);
  ASSERT_EQ(scans.size(), 1u);
  const DeviceScan& s = scans[0];
  EXPECT_NEAR(s.angle_min_rad, -135.0 * kDeg, 1e-12);  // (0 - 540) * 2 pi / 1440
  EXPECT_NEAR(s.angle_increment_rad, 0.25 * kDeg, 1e-12);
  EXPECT_DOUBLE_EQ(s.scan_time_s, 0.025);  // 60 / 2400 rpm
  EXPECT_DOUBLE_EQ(s.range_min_m, 0.02);
  EXPECT_DOUBLE_EQ(s.range_max_m, 30.0);
  ASSERT_EQ(s.ranges_m.size(), 1081u);
  EXPECT_EQ(s.ranges_m[18], 0.0f);           // 19 mm: below DMIN, an error code
  EXPECT_FLOAT_EQ(s.ranges_m[19], 0.020f);   // 20 mm
  EXPECT_FLOAT_EQ(s.ranges_m[1080], 1.081f);
  EXPECT_TRUE(s.intensities.empty());
  EXPECT_EQ(s.device_scan_us, 7'000'000);
  // The block leaves when the sweep over steps 0..1080 ends: 1080 / 1440 x 25 ms.
  EXPECT_EQ(s.device_transmission_us, 7'018'750);
  const LinkCounters k = c.link->counters();
  EXPECT_EQ(k.scans, 1u);
  EXPECT_EQ(k.malformed, 0u);
  EXPECT_EQ(k.garbage_bytes, 0u);
  EXPECT_EQ(k.telegrams, 5u);  // QT, VV, PP, the MD acknowledgement, the scan
}

// The URG-04LX profile's asymmetric field (-119.53125 .. 119.8828125 deg in
// 360/1024 deg steps, 10 Hz): the emulator numbers its 682 steps 0..681 with
// the front at round(119.53125 / 0.3515625) = 340, and the link's geometry
// from that PP is the profile's again.
TEST(Scip2Link, AnAsymmetricFieldRoundTrips) {
  EmulatedGeometry g;
  g.angle_min_rad = -119.53125 * kDeg;
  g.resolution_rad = 0.3515625 * kDeg;
  g.beam_count = 682;
  g.rate_hz = 10.0;
  g.range_min_m = 0.02;
  g.range_max_m = 5.6;
  auto link = make_scip2_link();
  auto dev = make_scip2_emulator(g);
  for (const std::string& r : link->start()) link->feed(dev->on_bytes(r));
  const auto evs = drain(*link);
  EXPECT_EQ(of<LinkAnswer>(evs).back().text, "PP: UST-10LX, steps 0..681 front 340 of 1024, 20..5600 mm, 600 rpm");
  ASSERT_EQ(of<LinkSend>(evs).at(0).bytes, "MD0000068101000\n");
  link->feed(dev->on_bytes(of<LinkSend>(evs)[0].bytes));
  link->feed(dev->scan_bytes(scan_at(1'000'000, 682)));
  const auto scans = of<DeviceScan>(drain(*link));
  ASSERT_EQ(scans.size(), 1u);
  EXPECT_NEAR(scans[0].angle_min_rad, -119.53125 * kDeg, 1e-12);  // -340 x 2 pi / 1024
  EXPECT_NEAR(scans[0].angle_increment_rad, 0.3515625 * kDeg, 1e-12);
  EXPECT_EQ(scans[0].ranges_m.size(), 682u);
  EXPECT_DOUBLE_EQ(scans[0].scan_time_s, 0.1);
  // Sweep over steps 0..681: 681 / 1024 x 100 ms = 66.50390625 ms -> 66504 us.
  EXPECT_EQ(scans[0].device_transmission_us - scans[0].device_scan_us, 66'504);
}

TEST(Scip2Link, MeCarriesIntensities) {
  Connected c = connect(true);
  ASSERT_EQ(of<LinkSend>(c.handshake).at(0).bytes, "ME0000108001000\n");
  c.link->feed(c.device->scan_bytes(scan_at(1'000'000)));
  const auto scans = of<DeviceScan>(drain(*c.link));
  ASSERT_EQ(scans.size(), 1u);
  ASSERT_EQ(scans[0].intensities.size(), 1081u);
  EXPECT_EQ(scans[0].intensities[500], 600.0f);
  EXPECT_FLOAT_EQ(scans[0].ranges_m[500], 0.501f);
}

TEST(Scip2Link, ScanCounterCountsDevicePeriods) {
  Connected c = connect();
  for (const std::uint64_t t_us : {1'000'000u, 1'025'000u, 1'050'000u, 1'125'000u})  // 2 scans lost before the last
    c.link->feed(c.device->scan_bytes(scan_at(t_us)));
  const auto scans = of<DeviceScan>(drain(*c.link));
  ASSERT_EQ(scans.size(), 4u);
  EXPECT_EQ(scans[0].scan_counter, 0u);
  EXPECT_EQ(scans[1].scan_counter, 1u);
  EXPECT_EQ(scans[2].scan_counter, 2u);
  EXPECT_EQ(scans[3].scan_counter, 5u);
}

TEST(Scip2Link, ByteByByteGivesTheSameScan) {
  Connected c = connect();
  const std::string block = c.device->scan_bytes(scan_at(2'000'000));
  std::vector<DeviceScan> scans;
  for (std::size_t i = 0; i < block.size(); ++i) {
    c.link->feed(block.substr(i, 1));
    for (auto& s : of<DeviceScan>(drain(*c.link))) scans.push_back(s);
    if (i + 1 < block.size()) {
      EXPECT_TRUE(scans.empty()) << "acted on a partial block at byte " << i;
    }
  }
  ASSERT_EQ(scans.size(), 1u);
  EXPECT_FLOAT_EQ(scans[0].ranges_m[999], 1.0f);
}

TEST(Scip2Link, MalformedBlocksAreCountedAndNeverHandedOut) {
  Connected c = connect();
  const std::string good = c.device->scan_bytes(scan_at(3'000'000));
  std::string bad_sum = good;
  bad_sum[200] = bad_sum[200] == '0' ? '1' : '0';  // inside a data line
  // A lying count: the echo says steps 0..1080, a value is missing (the last line 3 characters short).
  std::string lying = good;
  const std::size_t end = lying.size() - 2;                  // the LF ending the last data line
  const std::size_t start = lying.rfind('\n', end - 1) + 1;  // its first character
  std::string last = lying.substr(start, end - start - 1);   // its data, without the checksum
  last.resize(last.size() - 3);                               // one value fewer, the checksum right
  lying.replace(start, end - start, scip2::with_checksum(last));
  // An echo for other steps than asked for (self-consistent).
  std::vector<std::uint32_t> r(11, 1000);
  const std::string other_steps = scip2::format_scan({false, 0, 10, 1, 0, 0}, 5, r, {});
  c.link->feed("\x07garbage\n" + bad_sum + lying + other_steps + good);
  const auto evs = drain(*c.link);
  const auto errors = of<LinkError>(evs);
  ASSERT_EQ(errors.size(), 3u);
  EXPECT_NE(errors[0].what.find("bad checksum"), std::string::npos) << errors[0].what;
  EXPECT_NE(errors[1].what.find("the echo asks for 1081 values"), std::string::npos) << errors[1].what;
  EXPECT_NE(errors[2].what.find("echo does not match the request MD0000108001000"), std::string::npos)
      << errors[2].what;
  EXPECT_EQ(of<DeviceScan>(evs).size(), 1u);
  EXPECT_EQ(c.link->counters().malformed, 3u);
  EXPECT_EQ(c.link->counters().garbage_bytes, 9u);
  EXPECT_EQ(c.link->counters().scans, 1u);
}

// Every single-byte corruption of a scan block, followed by two good blocks:
// no scan ever carries other values than the good ones, and the stream
// recovers (a corrupted terminator may take the next block with it, never
// the one after).
TEST(Scip2Link, NoSingleByteCorruptionPassesAsOtherData) {
  Connected c = connect();
  const std::string good = c.device->scan_bytes(scan_at(6'000'000));
  const std::vector<float> want = of<DeviceScan>([&] {
    c.link->feed(good);
    return drain(*c.link);
  }()).at(0).ranges_m;
  std::size_t accepted_corrupt = 0;
  for (const unsigned char flip : {0x01, 0x40}) {
    for (std::size_t i = 0; i < good.size(); ++i) {
      std::string bad = good;
      bad[i] = static_cast<char>(static_cast<unsigned char>(bad[i]) ^ flip);
      c.link->start();  // a clean state each time; the parameters come back below
      c.link->feed(c.device->on_bytes("PP\n"));
      drain(*c.link);
      c.link->feed(bad + good + good);
      const auto scans = of<DeviceScan>(drain(*c.link));
      ASSERT_GE(scans.size(), 1u) << "byte " << i << " ^ " << int{flip};
      ASSERT_LE(scans.size(), 3u);
      for (const DeviceScan& s : scans) ASSERT_EQ(s.ranges_m, want) << "byte " << i << " ^ " << int{flip};
      if (scans.size() == 3) {
        ++accepted_corrupt;
        EXPECT_TRUE(i == 11 || i == 13 || i == 14) << "byte " << i << " ^ " << int{flip};
      }
    }
  }
  // Only echo digits that change nothing leave a block whole (^ 0x01 keeps a
  // digit a digit): cluster 01 -> 00 (the same) and the remaining-scan count.
  EXPECT_EQ(accepted_corrupt, 3u);
}

TEST(Scip2Link, DeviceErrorsAndABlockCutByADisconnect) {
  Connected c = connect();
  c.link->feed("MD0000108001000\n0Ee\n\n");
  auto answers = of<LinkAnswer>(drain(*c.link));
  ASSERT_EQ(answers.size(), 1u);
  EXPECT_TRUE(answers[0].device_error);
  EXPECT_EQ(answers[0].text, "MD0000108001000: status 0E");
  EXPECT_EQ(c.link->counters().device_errors, 1u);
  // Half a scan, then the connection breaks: start() drops it without counting.
  const std::string block = c.device->scan_bytes(scan_at(4'000'000));
  c.link->feed(block.substr(0, block.size() / 2));
  EXPECT_TRUE(drain(*c.link).empty());
  c.link->start();
  const auto before = c.link->counters();
  // The new connection's first bytes: the rest of the old block (garbage, no echo), then a QT answer.
  c.link->feed(block.substr(block.size() / 2) + "QT\n00P\n\n");
  const auto evs = drain(*c.link);
  EXPECT_TRUE(of<LinkError>(evs).empty());
  EXPECT_EQ(of<LinkAnswer>(evs).size(), 1u);
  EXPECT_EQ(c.link->counters().malformed, before.malformed);
  // Scans before the new PP answer cannot be placed: ignored, not malformed.
  c.link->feed(c.device->scan_bytes(scan_at(4'025'000)));
  EXPECT_TRUE(of<DeviceScan>(drain(*c.link)).empty());
  EXPECT_EQ(c.link->counters().malformed, before.malformed);
}

// Through the session: the 24-bit millisecond clock wraps mid-stream and the
// stamps keep rising by one period.
TEST(Scip2Link, TheSessionUnwrapsTheTimestampWrap) {
  ScannerSessionConfig cfg;
  cfg.endpoint = "10.0.0.5:10940";
  cfg.protocol = ScanProtocol::kScip2;
  const TimeUs t0 = 10'000'000;
  constexpr DurationUs kEpoch = 1'700'000'000'000'000;
  ScannerSession session(cfg, t0);
  session.tick(t0);
  auto dev = make_scip2_emulator(ust10lx());
  std::string to_device;
  for (const auto& s : test::actions_of<ScannerSession::Send>(session.on_connected(t0))) to_device += s.bytes;
  auto a = session.on_bytes(dev->on_bytes(to_device), t0 + 1000, t0 + 1000 + kEpoch);
  const auto md = test::actions_of<ScannerSession::Send>(a);
  ASSERT_EQ(md.size(), 1u);
  session.on_bytes(dev->on_bytes(md[0].bytes), t0 + 2000, t0 + 2000 + kEpoch);
  // Scans 25 ms apart from 100 ms before the wrap at 2^24 ms; each arrives 18.75 ms + 0.5 ms after its measurement.
  const std::uint64_t wrap_us = (std::uint64_t{1} << 24) * 1000;
  std::vector<StampedScan> stamped;
  for (int k = 0; k < 8; ++k) {
    const std::uint64_t device_us = wrap_us - 100'000 + 25'000 * static_cast<std::uint64_t>(k);
    const TimeUs arrival = t0 + 100'000 + 25'000 * k + 19'250;
    for (const auto& p : test::actions_of<ScannerSession::PublishScan>(
             session.on_bytes(dev->scan_bytes(scan_at(device_us)), arrival, arrival + kEpoch)))
      stamped.push_back(p.scan);
  }
  ASSERT_EQ(stamped.size(), 8u);
  for (int k = 1; k < 8; ++k) {
    EXPECT_EQ(stamped[k].device_us - stamped[k - 1].device_us, 25'000) << k;
    EXPECT_EQ(stamped[k].host_utime - stamped[k - 1].host_utime, 25'000) << k;
    EXPECT_EQ(stamped[k].scan.scan_counter, stamped[k - 1].scan.scan_counter + 1) << k;
  }
  EXPECT_EQ(stamped[4].device_us, static_cast<TimeUs>(wrap_us));  // raw 0: one period on, not a restart
  EXPECT_EQ(stamped[4].scan.device_scan_us, 0);
  EXPECT_EQ(session.clock_resets(), 0);
  EXPECT_EQ(session.counters().seq_gaps, 0u);
  // The host stamp is the arrival less the sweep (18.75 ms): the 0.5 ms transport cannot be told apart.
  EXPECT_EQ(stamped[0].host_utime, t0 + 100'000 + 500 + kEpoch);
}

}  // namespace
}  // namespace ssm::core
