// CoLa-B codec and framer: SICK's own frames (recorded from real LMS111,
// LMS511 and TiM781 scanners, tests/data/devices/sick/) and every malformed kind.
#include "ssm/core/devices/cola_b.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "devices/cola_b_fixtures.hpp"

namespace ssm::core::colab {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

using test::recorded_frames;
using test::payload_of;

cola::ScanTelegram scan_ok(std::string_view payload) {
  const Parsed p = parse_payload(payload);
  if (const auto* e = std::get_if<cola::ParseError>(&p)) ADD_FAILURE() << e->what;
  return std::holds_alternative<cola::ScanTelegram>(p) ? std::get<cola::ScanTelegram>(p) : cola::ScanTelegram{};
}

Message message_ok(std::string_view payload) {
  const Parsed p = parse_payload(payload);
  EXPECT_TRUE(std::holds_alternative<Message>(p));
  return std::holds_alternative<Message>(p) ? std::get<Message>(p) : Message{};
}

DeviceScan decode_ok(const cola::ScanTelegram& t) {
  auto d = cola::decode_scan(t);
  if (const auto* e = std::get_if<cola::ParseError>(&d)) ADD_FAILURE() << e->what;
  return std::holds_alternative<DeviceScan>(d) ? std::get<DeviceScan>(d) : DeviceScan{};
}

std::string error_of(std::string_view payload) {
  const Parsed p = parse_payload(payload);
  EXPECT_TRUE(std::holds_alternative<cola::ParseError>(p));
  return std::holds_alternative<cola::ParseError>(p) ? std::get<cola::ParseError>(p).what : std::string();
}

TEST(ColaB, KnownFramesLengthsAndChecksums) {
  EXPECT_EQ(frame(run_request()), std::string("\x02\x02\x02\x02\x00\x00\x00\x07sMN Run\x19", 16));
  const std::string state = frame(device_state_request());
  EXPECT_EQ(state.substr(0, 8), std::string("\x02\x02\x02\x02\x00\x00\x00\x11", 8));  // 17
  EXPECT_EQ(static_cast<std::uint8_t>(state.back()), 0x30);
}

TEST(ColaB, RequestsAreByteForByteWhatSopasSends) {
  // lms111_cola_b.hex: SetAccessMode, its answer, sEN, sEA, Run, sAN Run, SCdevicestate, sRA.
  const auto f = recorded_frames("lms111_cola_b.hex");
  ASSERT_EQ(f.size(), 9u);
  EXPECT_EQ(frame(set_access_mode_request(3, 0xF4724744u)), f[0]);
  EXPECT_EQ(frame(scandata_request(true)), f[2]);
  EXPECT_EQ(frame(run_request()), f[4]);
  EXPECT_EQ(frame(device_state_request()), f[6]);
  // The answers: kind, name and one status byte each.
  const Message access = message_ok(payload_of(f[1]));
  EXPECT_EQ(access.kind, "sAN");
  EXPECT_EQ(access.name, "SetAccessMode");
  EXPECT_EQ(access.args, "\x01");
  EXPECT_EQ(message_ok(payload_of(f[3])).text(), "sEA LMDscandata 01");
  EXPECT_EQ(message_ok(payload_of(f[5])).text(), "sAN Run 01");
  EXPECT_EQ(message_ok(payload_of(f[7])).text(), "sRA SCdevicestate 00");
  // Re-encoding a parsed answer gives the recorded payload back.
  EXPECT_EQ(frame(access.payload()), f[1]);
}

TEST(ColaB, RefusalCarriesItsErrorCode) {
  const auto f = recorded_frames("lms511_cola_b.hex");
  const Message m = message_ok(payload_of(f[0]));  // "sFA" 00 03
  EXPECT_EQ(m.kind, "sFA");
  EXPECT_EQ(error_code(m), 3);
  EXPECT_EQ(m.text(), "sFA 0003");
  EXPECT_FALSE(error_code(message_ok("sAN Run \x01")).has_value());
}

TEST(ColaB, RecordedLms111ScanEveryField) {
  const auto f = recorded_frames("lms111_cola_b.hex");
  const cola::ScanTelegram t = scan_ok(payload_of(f[8]));
  // Read off the frame's hex by hand (payload offset 16 onwards).
  EXPECT_EQ(t.command, "sSN");
  EXPECT_EQ(t.version, 1u);
  EXPECT_EQ(t.device_number, 1u);
  EXPECT_EQ(t.serial, 0x0114097Au);
  EXPECT_EQ(t.status1, 1u);
  EXPECT_EQ(t.status2, 0u);
  EXPECT_EQ(t.telegram_counter, 0xF768u);
  EXPECT_EQ(t.scan_counter, 4u);
  EXPECT_EQ(t.time_since_startup_us, 0x74287D59u);
  EXPECT_EQ(t.time_of_transmission_us, 0x74288993u);
  EXPECT_EQ(t.outputs1, 1u);
  EXPECT_EQ(t.reserved, 0u);
  EXPECT_EQ(t.scan_frequency, 5000u);  // 50 Hz
  EXPECT_EQ(t.measurement_frequency, 360u);
  EXPECT_TRUE(t.encoders.empty());
  ASSERT_EQ(t.channels16.size(), 1u);
  EXPECT_TRUE(t.channels8.empty());
  const cola::Channel& d = t.channels16[0];
  EXPECT_EQ(d.name, "DIST1");
  EXPECT_EQ(d.scale, 1.0f);
  EXPECT_EQ(d.start_angle, -450000);
  EXPECT_EQ(d.step, 5000u);
  ASSERT_EQ(d.values.size(), 541u);
  EXPECT_EQ(d.values[0], 0x5Du);
  EXPECT_EQ(d.values[540], 0x4Du);
  EXPECT_FALSE(t.position || t.device_name || t.comment || t.event);
  ASSERT_TRUE(t.time.has_value());  // 07B2 01 01 02 37 22 000D90A8
  EXPECT_EQ(t.time->year, 1970u);
  EXPECT_EQ(t.time->hour, 2u);
  EXPECT_EQ(t.time->minute, 0x37u);
  EXPECT_EQ(t.time->second, 0x22u);
  EXPECT_EQ(t.time->microsecond, 889000u);
  const DeviceScan s = decode_ok(t);
  ASSERT_EQ(s.ranges_m.size(), 541u);
  EXPECT_FLOAT_EQ(s.ranges_m[0], 0.093f);
  EXPECT_NEAR(s.angle_min_rad, -135.0 * kDeg, 1e-12);
  EXPECT_NEAR(s.angle_increment_rad, 0.5 * kDeg, 1e-12);
  EXPECT_NEAR(s.scan_time_s, 0.02, 1e-12);
  EXPECT_NEAR(s.range_max_m, 65.535, 1e-9);
  EXPECT_TRUE(s.intensities.empty());
  EXPECT_EQ(s.extra_echoes, 0u);
}

TEST(ColaB, RecordedTim781ScansWithRssi) {
  const auto f = recorded_frames("tim781_cola_b.hex");
  ASSERT_EQ(f.size(), 2u);
  const cola::ScanTelegram a = scan_ok(payload_of(f[0])), b = scan_ok(payload_of(f[1]));
  EXPECT_EQ(a.scan_counter, 39236u);
  EXPECT_EQ(b.scan_counter, 39237u);
  EXPECT_EQ(a.telegram_counter, 39216u);
  EXPECT_EQ(a.scan_frequency, 1500u);  // 15 Hz
  EXPECT_EQ(a.inputs1, 1u);
  EXPECT_EQ(b.time_since_startup_us, 0xC0DDC307u);
  ASSERT_EQ(a.channels16.size(), 2u);
  EXPECT_EQ(a.channels16[1].name, "RSSI1");
  EXPECT_EQ(a.channels16[0].step, 3333u);  // the datasheet's 0.33 deg
  const DeviceScan s = decode_ok(a);
  ASSERT_EQ(s.ranges_m.size(), 811u);
  ASSERT_EQ(s.intensities.size(), 811u);
  EXPECT_FLOAT_EQ(s.ranges_m[0], 1.356f);
  EXPECT_FLOAT_EQ(s.intensities[0], 10421.0f);
  EXPECT_NEAR(s.angle_increment_rad, 0.3333 * kDeg, 1e-12);
  EXPECT_NEAR(s.scan_time_s, 1.0 / 15.0, 1e-12);
}

TEST(ColaB, RecordedLms511ScanWithEightBitRssi) {
  const auto f = recorded_frames("lms511_cola_b.hex");
  const cola::ScanTelegram t = scan_ok(payload_of(f[1]));
  EXPECT_EQ(t.version, 0u);
  ASSERT_EQ(t.channels8.size(), 1u);
  EXPECT_EQ(t.channels8[0].name, "RSSI1");
  const DeviceScan s = decode_ok(t);
  ASSERT_EQ(s.ranges_m.size(), 1141u);
  ASSERT_EQ(s.intensities.size(), 1141u);
  EXPECT_FLOAT_EQ(s.intensities[0], 254.0f);
  EXPECT_FLOAT_EQ(s.ranges_m[0], 1.305f);
  EXPECT_NEAR(s.angle_min_rad, -95.0 * kDeg, 1e-12);  // start -5 deg SICK
  EXPECT_NEAR(s.angle_increment_rad, 0.1667 * kDeg, 1e-12);
}

TEST(ColaB, EncodingARecordedScanGivesItsBytesBack) {
  // Every field is read and written at its width, or the bytes would differ.
  for (const char* file : {"lms111_cola_b.hex", "tim781_cola_b.hex", "lms511_cola_b.hex"}) {
    const std::string wire = recorded_frames(file).back();
    EXPECT_EQ(frame(encode_scan(scan_ok(payload_of(wire)))), wire) << file;
  }
}

// Every optional block, with values that use each field's full width.
cola::ScanTelegram everything() {
  cola::ScanTelegram t;
  t.command = "sRA";
  t.version = 0xFFFF;
  t.device_number = 0xABCD;
  t.serial = 0xFEDCBA98u;
  t.status1 = 0xFF;
  t.status2 = 2;
  t.telegram_counter = 0xFFFE;
  t.scan_counter = 0xFFFF;
  t.time_since_startup_us = 0xFFFFFFFFu;
  t.time_of_transmission_us = 0x80000001u;
  t.inputs1 = 3;
  t.inputs2 = 4;
  t.outputs1 = 5;
  t.outputs2 = 6;
  t.reserved = 0x1234;
  t.scan_frequency = 2500;
  t.measurement_frequency = 0xFFFFFFFFu;
  t.encoders = {{0xFFFFFFF0u, 0xFFFF}, {7, 8}};
  t.channels16.push_back({"DIST1", 2.0f, 0.5f, -450000, 2500, {100, 0, 65535}});
  t.channels16.push_back({"DIST2", 2.0f, 0.5f, -450000, 2500, {101, 1, 2}});
  t.channels8.push_back({"RSSI1", 1.0f, 0.0f, -450000, 2500, {255, 0, 17}});
  t.position = std::vector<std::uint32_t>{std::bit_cast<std::uint32_t>(1.5f), 0, 0, 0, 0,
                                          std::bit_cast<std::uint32_t>(-90.0f), 3, 1};
  t.device_name = "not defined";
  t.comment = "a comment, with spaces";
  t.time = cola::DeviceTime{2026, 12, 31, 23, 59, 58, 999999};
  t.event = cola::EventInfo{"FDIN", 0xDEADBEEFu, 123456, -900000};
  return t;
}

TEST(ColaB, EveryFieldRoundTrips) {
  const cola::ScanTelegram t = everything();
  const std::string wire = encode_scan(t);
  const cola::ScanTelegram back = scan_ok(wire);
  EXPECT_EQ(encode_scan(back), wire);
  EXPECT_EQ(back.command, "sRA");
  EXPECT_EQ(back.serial, 0xFEDCBA98u);
  EXPECT_EQ(back.status1, 0xFFu);
  EXPECT_EQ(back.time_since_startup_us, 0xFFFFFFFFu);
  EXPECT_EQ(back.reserved, 0x1234u);
  ASSERT_EQ(back.encoders.size(), 2u);
  EXPECT_EQ(back.encoders[0].position, 0xFFFFFFF0u);
  EXPECT_EQ(back.encoders[0].speed, 0xFFFFu);
  EXPECT_EQ(back.channels16[1].values, (std::vector<std::uint32_t>{101, 1, 2}));
  EXPECT_EQ(back.channels8[0].values, (std::vector<std::uint32_t>{255, 0, 17}));
  EXPECT_EQ(back.position, t.position);
  EXPECT_EQ(back.device_name.value_or(""), "not defined");
  EXPECT_EQ(back.comment.value_or(""), "a comment, with spaces");
  EXPECT_EQ(back.time->microsecond, 999999u);
  ASSERT_TRUE(back.event.has_value());
  EXPECT_EQ(back.event->type, "FDIN");
  EXPECT_EQ(back.event->angle, -900000);
  // Multi-echo: the first echo is used, the second counted.
  const DeviceScan s = decode_ok(back);
  EXPECT_EQ(s.extra_echoes, 1u);
  EXPECT_FLOAT_EQ(s.ranges_m[0], 0.2005f);  // 100 x 2 + 0.5 mm
  EXPECT_FLOAT_EQ(s.ranges_m[1], 0.0f);
  EXPECT_FLOAT_EQ(s.intensities[0], 255.0f);
}

// A one-beam scan whose value count is patched after encoding.
std::string with_count(std::uint16_t count, std::size_t values) {
  cola::ScanTelegram t;
  t.scan_frequency = 1500;
  t.channels16.push_back({"DIST1", 1.0f, 0.0f, -450000, 3333, std::vector<std::uint32_t>(values, 1234)});
  std::string p = encode_scan(t);
  // The count sits right before the values: command 16, header 36, encoder and
  // channel counts 2 + 2, channel header 19 bytes.
  const std::size_t at = 16 + 36 + 2 + 2 + 19;
  p[at] = static_cast<char>(count >> 8);
  p[at + 1] = static_cast<char>(count & 0xFF);
  return p;
}

TEST(ColaB, ALyingBeamCountIsAnError) {
  EXPECT_FALSE(std::holds_alternative<cola::ParseError>(parse_payload(with_count(811, 811))));
  // Says 811, carries 700 values and the 12 bytes of the trailing flags.
  EXPECT_NE(error_of(with_count(811, 700)).find("DIST1 value count: 811 announced but only 1412 bytes left"),
            std::string::npos);
  // Says 700, carries 811: the extra values are read as the trailing blocks.
  EXPECT_FALSE(error_of(with_count(700, 811)).empty());
  EXPECT_NE(error_of(with_count(20000, 811)).find("exceeds limit"), std::string::npos);
}

TEST(ColaB, RejectsBadFieldsAndEveryTruncation) {
  const std::string good = encode_scan(everything());
  // (16 or 17 bytes are "sRA LMDscandata " and at most one argument byte: an answer.)
  for (std::size_t n = 18; n < good.size(); ++n) EXPECT_FALSE(error_of(good.substr(0, n)).empty()) << n;
  EXPECT_NE(error_of(good + "x").find("1 unexpected trailing bytes"), std::string::npos);
  cola::ScanTelegram t = everything();
  t.scan_frequency = 0;
  EXPECT_EQ(error_of(encode_scan(t)), "scan frequency is 0");
  t = everything();
  t.channels16[0].scale = 0.0f;
  EXPECT_EQ(error_of(encode_scan(t)), "DIST1 scale factor must be > 0");
  t.channels16[0].scale = std::bit_cast<float>(0x7FC00000u);  // NaN
  EXPECT_NE(error_of(encode_scan(t)).find("not a finite"), std::string::npos);
  t = everything();
  t.device_name = std::string(cola::kMaxStringBytes + 1, 'n');
  EXPECT_NE(error_of(encode_scan(t)).find("exceeds limit"), std::string::npos);
  // A flag that is neither 0 nor 1: the last two bytes are the event flag.
  t = everything();
  t.event.reset();
  std::string p = encode_scan(t);
  p.back() = 2;
  EXPECT_EQ(error_of(p), "event flag: flag must be 0 or 1, got 2");
  EXPECT_EQ(error_of("s"), "payload shorter than a command");
  EXPECT_EQ(error_of("sMNRun"), "sMN: no name after the command");
  EXPECT_NE(error_of("xyz abc").find("not a CoLa command"), std::string::npos);
}

TEST(ColaB, AnswerToSEnIsNotScanData) {
  EXPECT_TRUE(std::holds_alternative<Message>(parse_payload("sSN LMDscandata \x01")));
  EXPECT_TRUE(std::holds_alternative<Message>(parse_payload("sSN LMDscandata")));
}

TEST(ColaB, ScanConfigRoundTripAndBounds) {
  const ScanConfig c{1500, {{3333, -450000, 2250000}}};
  const std::string args = encode_scan_config(c);
  EXPECT_EQ(args.size(), 4u + 2u + 12u);
  const auto back = parse_scan_config(args);
  ASSERT_TRUE(std::holds_alternative<ScanConfig>(back));
  const ScanConfig& b = std::get<ScanConfig>(back);
  EXPECT_EQ(b.scan_frequency, 1500u);
  ASSERT_EQ(b.sectors.size(), 1u);
  EXPECT_EQ(b.sectors[0].start_angle, -450000);
  EXPECT_EQ(b.sectors[0].stop_angle, 2250000);
  EXPECT_TRUE(std::holds_alternative<cola::ParseError>(parse_scan_config(args.substr(0, 10))));
  EXPECT_TRUE(std::holds_alternative<cola::ParseError>(parse_scan_config(args + "z")));
  std::string many = args;
  many[5] = 5;  // 5 sectors > kMaxSectors
  EXPECT_TRUE(std::holds_alternative<cola::ParseError>(parse_scan_config(many)));
}

// --- Framer ---

std::vector<FrameEvent> drain(Framer& f) {
  std::vector<FrameEvent> out;
  while (auto ev = f.next()) out.push_back(std::move(*ev));
  return out;
}

TEST(ColaBFramer, ByteByByteNeverActsOnAPartialFrame) {
  const std::string wire = recorded_frames("tim781_cola_b.hex")[0];
  Framer f;
  for (std::size_t i = 0; i + 1 < wire.size(); ++i) {
    f.feed(wire.substr(i, 1));
    ASSERT_FALSE(f.next().has_value()) << i;
  }
  f.feed(wire.substr(wire.size() - 1));
  const auto evs = drain(f);
  ASSERT_EQ(evs.size(), 1u);
  EXPECT_EQ(std::get<std::string>(evs[0]), payload_of(wire));
  EXPECT_EQ(f.garbage_bytes(), 0u);
  EXPECT_EQ(f.buffered_bytes(), 0u);
}

TEST(ColaBFramer, ResynchronisesAfterGarbageAndBadFrames) {
  const std::string a = frame(run_request()), b = frame(device_state_request());
  std::string bad_sum = a;
  bad_sum.back() ^= 0x01;
  std::string short_len = a;
  short_len[7] = 5;  // 5 of 7 payload bytes: the checksum is read from the payload
  std::string low_len = a;
  low_len[7] = 2;  // below the 3-byte minimum
  std::string huge = a;
  huge[4] = 0x7F;  // ~2 GiB
  Framer f;
  // A stray 0x02 right before a frame: the marker is found one byte later.
  f.feed("junk\x02" + a + bad_sum + b + short_len + b + low_len + b + huge + b + "\x02\x02");
  const auto evs = drain(f);
  ASSERT_EQ(evs.size(), 9u);
  EXPECT_EQ(std::get<std::string>(evs[0]), "sMN Run");
  EXPECT_EQ(std::get<FrameError>(evs[1]).what, "checksum mismatch (length 7)");
  EXPECT_EQ(std::get<std::string>(evs[2]), "sRN SCdevicestate");
  EXPECT_EQ(std::get<FrameError>(evs[3]).what, "checksum mismatch (length 5)");
  EXPECT_EQ(std::get<std::string>(evs[4]), "sRN SCdevicestate");
  EXPECT_NE(std::get<FrameError>(evs[5]).what.find("below the minimum"), std::string::npos);
  EXPECT_EQ(std::get<std::string>(evs[6]), "sRN SCdevicestate");
  EXPECT_NE(std::get<FrameError>(evs[7]).what.find("exceeds the limit 65536"), std::string::npos);
  EXPECT_EQ(std::get<std::string>(evs[8]), "sRN SCdevicestate");
  EXPECT_EQ(f.bad_checksums(), 2u);
  EXPECT_EQ(f.bad_lengths(), 1u);
  EXPECT_EQ(f.oversized(), 1u);
  // "junk" + the stray 0x02, and each bad frame's bytes (16 each).
  EXPECT_EQ(f.garbage_bytes(), 5u + 4 * 16u);
  EXPECT_EQ(f.buffered_bytes(), 2u);  // "\x02\x02" may start a marker
}

TEST(ColaBFramer, ALengthTooLongSwallowsNoGoodFrameBehindIt) {
  std::string lying = frame(run_request());
  lying[7] = 7 + 10;  // ten bytes too long: the checksum is read inside the next frame
  const std::string b = frame(device_state_request());
  Framer f;
  f.feed(lying + b);
  const auto evs = drain(f);
  ASSERT_EQ(evs.size(), 2u);
  EXPECT_TRUE(std::holds_alternative<FrameError>(evs[0]));
  EXPECT_EQ(std::get<std::string>(evs[1]), "sRN SCdevicestate");
}

TEST(ColaBFramer, AHostileLengthNeverBuffersMoreThanOneLargestFrame) {
  Framer f;
  std::string header("\x02\x02\x02\x02\x00\x00\xFF\xFE", 8);  // 65534: legal, so it waits
  f.feed(header);
  const std::string chunk(100000, 'A');
  f.feed(chunk);
  EXPECT_LE(f.buffered_bytes(), kHeaderBytes + kMaxPayloadBytes + 1);
  EXPECT_EQ(drain(f).size(), 1u);  // the checksum (0 for 65534 'A's, not 'A') fails once all are in
  EXPECT_EQ(f.bad_checksums(), 1u);
  EXPECT_EQ(f.buffered_bytes(), 0u);
}

TEST(ColaBFramer, ResetForgetsAPartialFrameWithoutCounting) {
  const std::string a = frame(run_request());
  Framer f;
  f.feed(a.substr(0, 10));
  f.reset();
  f.feed(a);
  const auto evs = drain(f);
  ASSERT_EQ(evs.size(), 1u);
  EXPECT_EQ(std::get<std::string>(evs[0]), "sMN Run");
  EXPECT_EQ(f.garbage_bytes() + f.bad_checksums() + f.bad_lengths() + f.oversized(), 0u);
}

TEST(ColaBFramer, FuzzRandomAndMutatedBytesNeverCrash) {
  std::mt19937_64 rng(4711);
  std::uniform_int_distribution<int> byte(0, 255);
  const auto tim = recorded_frames("tim781_cola_b.hex");
  const std::vector<std::string> seeds = {tim[0], frame(encode_scan(everything())), frame(run_request())};
  Framer f;
  int scans = 0, errors = 0, clean = 0;
  for (int iter = 0; iter < 1500; ++iter) {
    std::string s = seeds[static_cast<std::size_t>(iter) % seeds.size()];
    if (iter % 5 == 1) {
      s = tim[0];  // a good frame after whatever came before
      ++clean;
    } else if (iter % 4 == 0) {
      s.assign(static_cast<std::size_t>(byte(rng) * 8), '\0');
      for (char& c : s) c = static_cast<char>(byte(rng) % 4 == 0 ? 2 : byte(rng));
    } else {
      for (int k = 0, flips = 1 + byte(rng) % 4; k < flips && !s.empty(); ++k) {
        const auto pos = static_cast<std::size_t>(rng() % s.size());
        if (byte(rng) % 2) s[pos] = static_cast<char>(byte(rng));
        else s.erase(pos, 1 + rng() % 8);
      }
    }
    f.feed(s);
    while (auto ev = f.next()) {
      const auto* payload = std::get_if<std::string>(&*ev);
      if (!payload) {
        ++errors;
        continue;
      }
      const Parsed p = parse_payload(*payload);
      if (const auto* t = std::get_if<cola::ScanTelegram>(&p)) {
        const auto d = cola::decode_scan(*t);
        if (const auto* scan = std::get_if<DeviceScan>(&d)) {
          ++scans;
          EXPECT_EQ(scan->ranges_m.size(), t->find16("DIST1")->values.size());
        }
      } else if (std::holds_alternative<cola::ParseError>(p)) {
        ++errors;
      }
    }
    EXPECT_LE(f.buffered_bytes(), kHeaderBytes + kMaxPayloadBytes + 1);
  }
  EXPECT_GT(errors, 100);             // mutations are caught by the checksum or the parser
  EXPECT_GE(scans, clean * 9 / 10);   // and the framer finds the good frames behind them
}

}  // namespace
}  // namespace ssm::core::colab
