#include "ssm/core/devices/cola_stream.hpp"

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

namespace ssm::core::cola {
namespace {

// 3 beams of 1000, 2000, 0 mm; scan counter 5; 25 Hz.
const std::string kScan =
    std::string(1, kStx) +
    "sSN LMDscandata 1 1 1 0 0 5 5 3E8 7D0 0 0 0 0 0 9C4 168 0 1 "
    "DIST1 3F800000 00000000 FFF92230 9C4 3 3E8 7D0 0 0 0 0 0 0" + std::string(1, kEtx);

std::vector<StreamEvent> drain(ScanStream& s) {
  std::vector<StreamEvent> out;
  while (auto ev = s.next()) out.push_back(std::move(*ev));
  return out;
}

int count_scans(const std::vector<StreamEvent>& evs) {
  int n = 0;
  for (const auto& e : evs) n += std::holds_alternative<DecodedScan>(e);
  return n;
}

TEST(ColaStream, ByteByByteGivesOneWholeScan) {
  ScanStream s;
  std::vector<StreamEvent> evs;
  for (const char ch : kScan) {
    s.feed(std::string_view(&ch, 1));
    for (auto& e : drain(s)) evs.push_back(std::move(e));
  }
  ASSERT_EQ(evs.size(), 1u);
  const auto& scan = std::get<DecodedScan>(evs[0]);
  ASSERT_EQ(scan.ranges_m.size(), 3u);
  EXPECT_FLOAT_EQ(scan.ranges_m[0], 1.0f);
  EXPECT_FLOAT_EQ(scan.ranges_m[1], 2.0f);
  EXPECT_FLOAT_EQ(scan.ranges_m[2], 0.0f);
  EXPECT_EQ(scan.scan_counter, 5u);
  EXPECT_DOUBLE_EQ(scan.scan_time_s, 0.04);
  EXPECT_NEAR(scan.range_max_m, 65.535, 1e-9);
  EXPECT_EQ(s.counters().scans, 1u);
  EXPECT_EQ(s.counters().malformed, 0u);
}

TEST(ColaStream, SeveralTelegramsInOneReadAndAnswers) {
  ScanStream s;
  s.feed(frame("sEA LMDscandata 1") + kScan + kScan + frame("sFA 5") + kScan);
  const auto evs = drain(s);
  EXPECT_EQ(evs.size(), 5u);
  EXPECT_EQ(count_scans(evs), 3);
  EXPECT_EQ(s.counters().other, 2u);
  EXPECT_EQ(s.counters().device_errors, 1u);
}

TEST(ColaStream, GarbageBetweenTelegramsIsCountedNotPublished) {
  ScanStream s;
  s.feed("hello\r\n" + kScan + "xx\xff" + kScan);
  const auto evs = drain(s);
  EXPECT_EQ(count_scans(evs), 2);
  EXPECT_EQ(s.counters().garbage_bytes, 10u);
  EXPECT_EQ(s.counters().malformed, 0u);
}

TEST(ColaStream, TruncatedTelegramIsCountedAndTheNextOneSurvives) {
  ScanStream s;
  s.feed(kScan.substr(0, kScan.size() / 2) + kScan);  // cut off, then a whole one
  const auto evs = drain(s);
  ASSERT_EQ(evs.size(), 2u);
  EXPECT_TRUE(std::holds_alternative<ParseError>(evs[0]));
  EXPECT_TRUE(std::holds_alternative<DecodedScan>(evs[1]));
  EXPECT_EQ(s.counters().malformed, 1u);
}

TEST(ColaStream, WrongCountIsMalformed) {
  std::string bad = kScan;
  bad.replace(bad.find("9C4 3 "), 6, "9C4 9 ");  // says 9 values, carries 3 (+ 6 trailer zeros)
  std::string worse = kScan;
  worse.replace(worse.find("9C4 3 "), 6, "9C4 FFFFFF ");  // huge count
  ScanStream s;
  s.feed(bad + worse + kScan);
  const auto evs = drain(s);
  EXPECT_EQ(count_scans(evs), 1);
  EXPECT_EQ(s.counters().malformed, 2u);
}

TEST(ColaStream, ResetDropsAPartialTelegramWithoutCountingIt) {
  ScanStream s;
  s.feed(kScan.substr(0, 40));
  s.reset();  // connection lost mid-telegram
  s.feed(kScan);
  const auto evs = drain(s);
  EXPECT_EQ(count_scans(evs), 1);
  EXPECT_EQ(s.counters().malformed, 0u);
}

TEST(ColaStream, RandomBytesNeverCrashAndNeverYieldScans) {
  std::mt19937 rng(42);
  std::uniform_int_distribution<int> byte(0, 255);
  ScanStream s;
  for (int round = 0; round < 200; ++round) {
    std::string junk(static_cast<std::size_t>(byte(rng)) * 4, '\0');
    for (auto& ch : junk) ch = static_cast<char>(byte(rng));
    s.feed(junk);
    (void)drain(s);
  }
  EXPECT_EQ(s.counters().scans, 0u);
  s.feed(std::string(1, kEtx) + kScan);
  EXPECT_EQ(count_scans(drain(s)), 1);
}

TEST(ColaStream, ExtraEchoesAreCountedPerScan) {
  // DIST1 and DIST2 (a two-echo device): the first echo is used, the second counted.
  const std::string two = std::string(1, kStx) +
                          "sSN LMDscandata 1 1 1 0 0 5 5 3E8 7D0 0 0 0 0 0 9C4 168 0 2 "
                          "DIST1 3F800000 00000000 FFF92230 9C4 2 3E8 7D0 "
                          "DIST2 3F800000 00000000 FFF92230 9C4 2 5DC BB8 0 0 0 0 0 0" + std::string(1, kEtx);
  ScanStream s;
  s.feed(two + two);
  const auto evs = drain(s);
  ASSERT_EQ(count_scans(evs), 2);
  EXPECT_FLOAT_EQ(std::get<DecodedScan>(evs[0]).ranges_m[1], 2.0f);
  EXPECT_EQ(std::get<DecodedScan>(evs[0]).extra_echoes, 1u);
  EXPECT_EQ(s.counters().extra_echoes, 2u);
}

TEST(ColaStream, ZeroScanFrequencyIsMalformed) {
  std::string t = kScan;
  t.replace(t.find("9C4 168"), 7, "0 168");
  ScanStream s;
  s.feed(t);
  const auto evs = drain(s);
  EXPECT_EQ(count_scans(evs), 0);
  EXPECT_EQ(s.counters().malformed, 1u);
}

TEST(ColaStream, DecodeOfAZeroFrequencyTelegramGivesZeroScanTime) {
  // decode_scan on a telegram built in code (not parsed): no division by zero.
  ScanTelegram t;
  t.scan_frequency = 0;
  t.channels16.push_back({"DIST1", 1.0f, 0.0f, 0, 2500, {1000}});
  const auto d = decode_scan(t);
  ASSERT_TRUE(std::holds_alternative<DecodedScan>(d));
  EXPECT_EQ(std::get<DecodedScan>(d).scan_time_s, 0.0);
}

}  // namespace
}  // namespace ssm::core::cola
