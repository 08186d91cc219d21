#include "ssm/core/devices/cola_a.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <numbers>
#include <random>

namespace ssm::core::cola {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// 5 beams, DIST1 and RSSI1, start -45 deg SICK (= -135 deg frame), 0.25 deg step, 25 Hz.
const char* kDistRssi =
    "sSN LMDscandata 1 1 89A27F 0 0 343 347 27477BA9 2747813B 0 0 7 0 0 9C4 168 0 2 "
    "DIST1 3F800000 00000000 FFF92230 9C4 5 3E8 7D0 0 1F4 FA0 "
    "RSSI1 3F800000 00000000 FFF92230 9C4 5 C8 64 0 FF 10 0 0 0 0 0 0";

// One encoder, DIST1 with scale 2.0 and offset 0.5 mm, start 0 (= -90 deg frame), 0.5 deg
// step, then name, comment and time blocks.
const char* kEncoder =
    "sSN LMDscandata 1 1 1234 0 0 1 2 3E8 7D0 0 0 0 0 0 1388 168 1 1A2B 3C 1 "
    "DIST1 40000000 3F000000 0 1388 3 64 0 C8 0 0 1 5 LMS01 1 3 abc 1 7EA C 1F 17 3B 3B F423F 0";

// Negative start angle -5 deg (FFFF3CB0), 0.5 deg step, 2 beams, no event flag at all.
const char* kNegative =
    "sSN LMDscandata 1 1 1 0 0 A B 10 20 0 0 0 0 0 9C4 168 0 1 "
    "DIST1 3F800000 00000000 FFFF3CB0 1388 2 2710 4E20 0 0 0 0 0";

ScanTelegram parse_ok(std::string_view body) {
  const Parsed p = parse_telegram(body);
  if (const auto* e = std::get_if<ParseError>(&p)) ADD_FAILURE() << e->what;
  EXPECT_TRUE(std::holds_alternative<ScanTelegram>(p));
  return std::holds_alternative<ScanTelegram>(p) ? std::get<ScanTelegram>(p) : ScanTelegram{};
}

DecodedScan decode_ok(const ScanTelegram& t) {
  auto d = decode_scan(t);
  if (const auto* e = std::get_if<ParseError>(&d)) ADD_FAILURE() << e->what;
  return std::holds_alternative<DecodedScan>(d) ? std::get<DecodedScan>(d) : DecodedScan{};
}

TEST(ColaA, DistAndRssiDecodeToExactRangesAndAngles) {
  const ScanTelegram t = parse_ok(kDistRssi);
  EXPECT_EQ(t.serial, 0x89A27Fu);
  EXPECT_EQ(t.telegram_counter, 835u);
  EXPECT_EQ(t.scan_counter, 839u);
  EXPECT_EQ(t.time_since_startup_us, 0x27477BA9u);
  EXPECT_EQ(t.time_of_transmission_us, 0x2747813Bu);
  EXPECT_EQ(t.outputs1, 7u);
  EXPECT_EQ(t.scan_frequency, 2500u);
  EXPECT_EQ(t.measurement_frequency, 360u);
  ASSERT_EQ(t.channels16.size(), 2u);
  EXPECT_EQ(t.channels16[0].start_angle, -450000);
  const DecodedScan s = decode_ok(t);
  ASSERT_EQ(s.ranges_m.size(), 5u);
  EXPECT_FLOAT_EQ(s.ranges_m[0], 1.0f);
  EXPECT_FLOAT_EQ(s.ranges_m[1], 2.0f);
  EXPECT_FLOAT_EQ(s.ranges_m[2], 0.0f);
  EXPECT_FLOAT_EQ(s.ranges_m[3], 0.5f);
  EXPECT_FLOAT_EQ(s.ranges_m[4], 4.0f);
  EXPECT_NEAR(s.angle_min_rad, -135.0 * kDeg, 1e-12);
  EXPECT_NEAR(s.angle_increment_rad, 0.25 * kDeg, 1e-12);
  EXPECT_NEAR(s.scan_time_s, 0.04, 1e-12);
  EXPECT_EQ(s.device_scan_us, 0x27477BA9);
  ASSERT_EQ(s.intensities.size(), 5u);
  EXPECT_FLOAT_EQ(s.intensities[0], 200.0f);
  EXPECT_FLOAT_EQ(s.intensities[3], 255.0f);
}

TEST(ColaA, EncodersScaleOffsetAndTrailingBlocks) {
  const ScanTelegram t = parse_ok(kEncoder);
  ASSERT_EQ(t.encoders.size(), 1u);
  EXPECT_EQ(t.encoders[0].position, 0x1A2Bu);
  EXPECT_EQ(t.encoders[0].speed, 0x3Cu);
  ASSERT_TRUE(t.device_name.has_value());
  EXPECT_EQ(*t.device_name, "LMS01");
  EXPECT_EQ(t.comment.value_or(""), "abc");
  ASSERT_TRUE(t.time.has_value());
  EXPECT_EQ(t.time->year, 2026u);
  EXPECT_EQ(t.time->microsecond, 999999u);
  const DecodedScan s = decode_ok(t);
  ASSERT_EQ(s.ranges_m.size(), 3u);
  EXPECT_FLOAT_EQ(s.ranges_m[0], 0.2005f);  // 100 x 2.0 + 0.5 mm
  EXPECT_FLOAT_EQ(s.ranges_m[1], 0.0f);     // raw 0 stays "no echo" despite the offset
  EXPECT_FLOAT_EQ(s.ranges_m[2], 0.4005f);
  EXPECT_NEAR(s.angle_min_rad, -90.0 * kDeg, 1e-12);
  EXPECT_NEAR(s.angle_increment_rad, 0.5 * kDeg, 1e-12);
  EXPECT_NEAR(s.scan_time_s, 0.02, 1e-12);
  EXPECT_TRUE(s.intensities.empty());
}

TEST(ColaA, NegativeStartAngle) {
  const ScanTelegram t = parse_ok(kNegative);
  EXPECT_EQ(t.channels16[0].start_angle, -50000);
  const DecodedScan s = decode_ok(t);
  EXPECT_NEAR(s.angle_min_rad, -95.0 * kDeg, 1e-12);
  ASSERT_EQ(s.ranges_m.size(), 2u);
  EXPECT_FLOAT_EQ(s.ranges_m[0], 10.0f);
  EXPECT_FLOAT_EQ(s.ranges_m[1], 20.0f);
}

TEST(ColaA, AngleConventionRoundTrip) {
  EXPECT_EQ(cola_angle_from_frame_rad(-135.0 * kDeg), -450000);
  EXPECT_EQ(cola_angle_from_frame_rad(0.0), 900000);
  EXPECT_NEAR(frame_angle_rad(900000), 0.0, 1e-15);
}

TEST(ColaA, FormatThenParseRoundTrips) {
  ScanTelegram t;
  t.serial = 42;
  t.scan_counter = 7;
  t.telegram_counter = 8;
  t.time_since_startup_us = 123456;
  t.time_of_transmission_us = 323456;
  t.scan_frequency = 2500;
  t.measurement_frequency = 360;
  t.encoders.push_back({5, 6});
  Channel d{"DIST1", 1.0f, 0.0f, -450000, 2500, {}};
  for (std::uint32_t i = 0; i < 1081; ++i) d.values.push_back(i * 13 % 20000);
  t.channels16.push_back(d);
  t.device_name = "sim";
  const std::string wire = format_telegram(t);
  ASSERT_EQ(wire.front(), kStx);
  ASSERT_EQ(wire.back(), kEtx);
  const ScanTelegram back = parse_ok(std::string_view(wire).substr(1, wire.size() - 2));
  EXPECT_EQ(back.serial, 42u);
  EXPECT_EQ(back.encoders.size(), 1u);
  ASSERT_EQ(back.channels16.size(), 1u);
  EXPECT_EQ(back.channels16[0].values, d.values);
  EXPECT_EQ(back.channels16[0].start_angle, -450000);
  EXPECT_EQ(back.device_name.value_or(""), "sim");
}

TEST(ColaA, AnswersAreNotScanData) {
  const Parsed p = parse_telegram("sEA LMDscandata 1");
  ASSERT_TRUE(std::holds_alternative<OtherTelegram>(p));
  EXPECT_EQ(std::get<OtherTelegram>(p).text, "sEA LMDscandata 1");
}

std::string with_replaced(std::string s, std::string_view from, std::string_view to) {
  const auto pos = s.find(from);
  EXPECT_NE(pos, std::string::npos);
  s.replace(pos, from.size(), to);
  return s;
}

void expect_error(std::string_view body, std::string_view containing) {
  const Parsed p = parse_telegram(body);
  ASSERT_TRUE(std::holds_alternative<ParseError>(p)) << body;
  EXPECT_NE(std::get<ParseError>(p).what.find(containing), std::string::npos) << std::get<ParseError>(p).what;
}

// A real LMS111 telegram whose device name is the factory default
// "not defined" (tests/data/devices/sick/lms111_cola_a_not_defined.txt says
// where it comes from): the name is read by its length, 11 bytes with a space.
std::string lms111_not_defined() {
  std::ifstream in(std::string(SSM_SOURCE_DIR) + "/tests/data/devices/sick/lms111_cola_a_not_defined.txt");
  EXPECT_TRUE(in.good());
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] != '#') return line;
  return {};
}

TEST(ColaA, RealLms111WithTheFactoryDefaultNameParses) {
  const std::string body = lms111_not_defined();
  ASSERT_NE(body.find(" 0 0 1 B not defined 0 1 7B2 "), std::string::npos);
  const ScanTelegram t = parse_ok(body);
  EXPECT_EQ(t.device_name.value_or(""), "not defined");
  EXPECT_FALSE(t.comment.has_value());
  ASSERT_TRUE(t.time.has_value());  // the block after the name is read from the right token
  EXPECT_EQ(t.time->year, 1970u);
  EXPECT_EQ(t.time->microsecond, 889000u);
  EXPECT_EQ(t.serial, 0x114097Au);
  const DecodedScan s = decode_ok(t);
  ASSERT_EQ(s.ranges_m.size(), 541u);
  EXPECT_FLOAT_EQ(s.ranges_m[0], 0.093f);
  EXPECT_FLOAT_EQ(s.ranges_m[540], 0.077f);
}

TEST(ColaA, CountedStringsAreByteExact) {
  // Name "a  b" (two spaces) and a comment with spaces round-trip.
  ScanTelegram t = parse_ok(kNegative);
  t.device_name = "a  b";
  t.comment = "x y z";
  const std::string wire = format_telegram(t);
  const ScanTelegram back = parse_ok(std::string_view(wire).substr(1, wire.size() - 2));
  EXPECT_EQ(back.device_name.value_or(""), "a  b");
  EXPECT_EQ(back.comment.value_or(""), "x y z");
  // A length that does not match the name is an error, not a shifted parse.
  const std::string body = lms111_not_defined();
  expect_error(with_replaced(body, "1 B not defined", "1 A not defined"), "name: length 10 ends inside a token");
  // Length 3 ends at a space: "not" is a name, then "defined" is no flag.
  expect_error(with_replaced(body, "1 B not defined", "1 3 not defined"), "comment flag: not a hex number: 'defined'");
  expect_error(body.substr(0, body.find("not defined") + 4), "truncated: name has length 11 but only 4 bytes left");
  expect_error(with_replaced(body, "1 B not defined", "1 101 not defined"), "name length 257 exceeds limit");
  // Length 0: no name, the next token is the comment flag.
  EXPECT_EQ(parse_ok(with_replaced(body, "1 B not defined", "1 0")).device_name.value_or("?"), "");
}

TEST(ColaA, PositionBlockHasEightValues) {
  // x, y, z, rotation x, y, z (REALs), rotation type, transmit-name flag;
  // then the name flag.
  const ScanTelegram t = parse_ok(with_replaced(kNegative, "4E20 0 0 0 0 0", "4E20 0 1 3F800000 0 0 0 0 42B40000 1 0 0 0 0 0"));
  ASSERT_TRUE(t.position.has_value());
  ASSERT_EQ(t.position->size(), kPositionValues);
  EXPECT_EQ((*t.position)[0], 0x3F800000u);
  EXPECT_EQ((*t.position)[5], 0x42B40000u);
  EXPECT_EQ((*t.position)[6], 1u);
  EXPECT_EQ((*t.position)[7], 0u);
}

TEST(ColaA, RejectsTruncatedTelegrams) {
  const std::string full = kDistRssi;
  // Cut after the header, inside DIST1 values, inside RSSI1 and before the trailing flags.
  expect_error(full.substr(0, full.find(" 0 2 DIST1")), "truncated");
  expect_error(full.substr(0, full.find(" 7D0 0 1F4")), "16-bit channel count");
  const std::string one = kNegative;
  expect_error(one.substr(0, one.find(" 4E20")), "DIST1 value count: 2 announced but only 1 tokens left");
  expect_error(full.substr(0, full.find("RSSI1") + 15), "truncated: missing RSSI1 offset");
  expect_error(full.substr(0, full.size() - 10), "truncated");
}

TEST(ColaA, RejectsWrongCounts) {
  // DIST1 announces 6 values but has 5: the RSSI1 name is read as a value.
  expect_error(with_replaced(kDistRssi, "9C4 5 3E8", "9C4 6 3E8"), "not a hex number");
  // 16-bit channel count 3 with two channels.
  expect_error(with_replaced(kDistRssi, "0 2 DIST1", "0 3 DIST1"), "");
  // One value too many: leftover tokens.
  expect_error(with_replaced(kNegative, "2 2710 4E20", "2 2710 4E20 1"), "");
  // RSSI1 beam count differs from DIST1's: parses, does not decode.
  const Parsed p = parse_telegram(with_replaced(kDistRssi, "9C4 5 C8 64 0 FF 10", "9C4 4 C8 64 0 FF"));
  ASSERT_TRUE(std::holds_alternative<ScanTelegram>(p));
  EXPECT_TRUE(std::holds_alternative<ParseError>(decode_scan(std::get<ScanTelegram>(p))));
}

TEST(ColaA, RejectsNonHexAndHugeCounts) {
  expect_error(with_replaced(kDistRssi, "343 347", "34G 347"), "telegram counter: not a hex number");
  expect_error(with_replaced(kDistRssi, "3E8 7D0", "3E8 -7D0"), "not a hex number");
  expect_error(with_replaced(kDistRssi, "9C4 5 3E8", "9C4 FFFFFFFF 3E8"), "exceeds limit");
  expect_error(with_replaced(kDistRssi, "9C4 5 3E8", "9C4 3000 3E8"), "tokens left");
  expect_error(with_replaced(kDistRssi, "168 0 2", "168 FFFFFFFF 2"), "encoder count");
  expect_error(with_replaced(kDistRssi, "3F800000 00000000 FFF92230 9C4 5 3E8",
                             "7FC00000 00000000 FFF92230 9C4 5 3E8"), "finite");  // NaN scale
  expect_error(with_replaced(kDistRssi, "3E8 7D0", "123456789 7D0"), "not a hex number");  // > 8 digits
  expect_error(with_replaced(kDistRssi, "3E8 7D0", "10000 7D0"), "out of range");  // > 16 bits
}

TEST(ColaA, FramerHandlesSplitsBatchesGarbageAndRestarts) {
  Framer f;
  const std::string a = frame(kDistRssi), b = frame(kNegative);
  // Split at every byte.
  for (const char c : a) f.feed(std::string_view(&c, 1));
  auto got = f.next();
  ASSERT_TRUE(got.has_value());
  EXPECT_EQ(*got, kDistRssi);
  EXPECT_FALSE(f.next().has_value());
  // Garbage, two telegrams in one read, a truncated one restarted by STX.
  f.feed("noise\x03 junk" + a + b + "\x02sSN LMDsc" + b);
  EXPECT_EQ(f.next().value_or(""), kDistRssi);
  EXPECT_EQ(f.next().value_or(""), kNegative);
  EXPECT_EQ(f.next().value_or(""), kNegative);
  EXPECT_FALSE(f.next().has_value());
  EXPECT_EQ(f.garbage_bytes(), 11u);
  EXPECT_EQ(f.truncated(), 1u);
}

TEST(ColaA, FramerBoundsItsBuffer) {
  Framer f;
  f.feed(std::string(1, kStx));
  const std::string chunk(64 * 1024, 'A');
  for (int i = 0; i < 8; ++i) f.feed(chunk);
  EXPECT_LE(f.buffered_bytes(), kMaxTelegramBytes);
  EXPECT_EQ(f.oversized(), 1u);
  f.feed(std::string(1, kEtx));
  EXPECT_FALSE(f.next().has_value());  // the oversized telegram is dropped
  f.feed(frame(kNegative));
  EXPECT_EQ(f.next().value_or(""), kNegative);
}

TEST(ColaA, FuzzRandomAndMutatedBytesNeverCrash) {
  std::mt19937_64 rng(12345);
  std::uniform_int_distribution<int> byte(0, 255);
  const std::string seeds[] = {frame(kDistRssi), frame(kEncoder), frame(kNegative)};
  Framer f;
  int scans = 0, errors = 0;
  for (int iter = 0; iter < 3000; ++iter) {
    std::string s;
    if (iter % 3 == 0) {
      const int n = byte(rng) * 4;
      for (int i = 0; i < n; ++i) s.push_back(static_cast<char>(byte(rng)));
    } else {
      s = seeds[iter % 3];
      const int flips = 1 + byte(rng) % 4;
      for (int k = 0; k < flips; ++k) {
        const auto pos = static_cast<std::size_t>(rng() % s.size());
        const int what = byte(rng) % 3;
        if (what == 0) s[pos] = static_cast<char>(byte(rng));
        else if (what == 1) s.erase(pos, 1 + rng() % 8);
        else s.insert(pos, std::string(1 + rng() % 3, "0 F-9\x02"[rng() % 6]));
        if (s.empty()) break;
      }
    }
    f.feed(s);
    while (auto body = f.next()) {
      const Parsed p = parse_telegram(*body);
      if (const auto* t = std::get_if<ScanTelegram>(&p)) {
        const auto d = decode_scan(*t);
        if (const auto* scan = std::get_if<DecodedScan>(&d)) {
          ++scans;
          EXPECT_EQ(scan->ranges_m.size(), t->find16("DIST1")->values.size());
        } else {
          ++errors;
        }
      } else if (std::holds_alternative<ParseError>(p)) {
        ++errors;
      }
    }
  }
  EXPECT_GT(errors, 100);  // mutations are mostly caught
  EXPECT_GT(scans, 0);     // and harmless ones (e.g. a changed digit) still decode
}

}  // namespace
}  // namespace ssm::core::cola
