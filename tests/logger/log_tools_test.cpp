#include "ssm/logger/log_tools.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "ssm/logger/lcm_types.hpp"
#include "ssm/logger/log_writer.hpp"
#include "test_messages.hpp"
#include "test_util.hpp"

namespace ssm::logger {
namespace {

// 2 s of SCAN_A at 10 Hz (21 scans) and an unknown payload on RAW at 1 Hz (3).
void write_sample(const std::filesystem::path& p) {
  LogWriter w(p);
  const std::vector<uint8_t> raw{9, 9, 9, 9, 9, 9, 9, 9, 1};
  for (int i = 0; i <= 20; ++i) {
    const auto scan = testing::encode(ssm::testing::make_scan(i, i, "A", 100));
    w.write("SCAN_A", 10'000'000 + 100'000LL * i, scan.data(), scan.size());
    if (i % 10 == 0) w.write("RAW", 10'000'000 + 100'000LL * i, raw.data(), raw.size());
  }
}

TEST(LogTools, InfoCountsRatesTypesAndDuration) {
  testing::TempDir dir;
  write_sample(dir / "s.lcm");
  const LogReader r(dir / "s.lcm");
  const LogInfo info = log_info(r, builtin_types());
  EXPECT_EQ(info.events, 24u);
  EXPECT_DOUBLE_EQ(info.duration_s, 2.0);
  ASSERT_EQ(info.channels.size(), 2u);
  const ChannelInfo& raw = info.channels[0];  // sorted by name
  EXPECT_EQ(raw.name, "RAW");
  EXPECT_EQ(raw.count, 3u);
  EXPECT_DOUBLE_EQ(raw.rate_hz, 1.0);
  EXPECT_EQ(raw.bytes, 27u);
  EXPECT_EQ(raw.types.begin()->first, "unknown 0x0909090909090909");
  const ChannelInfo& scan = info.channels[1];
  EXPECT_EQ(scan.count, 21u);
  EXPECT_DOUBLE_EQ(scan.rate_hz, 10.0);
  EXPECT_EQ(scan.types.size(), 1u);
  EXPECT_EQ(scan.types.begin()->second, 21u);
  EXPECT_EQ(scan.types.begin()->first, "ssm.laser_scan_t");
  std::ostringstream out;
  print_info(out, info);
  EXPECT_NE(out.str().find("duration: 2.000 s"), std::string::npos) << out.str();
  // 21 scans of 949 bytes: fingerprint 8, two int64 16, "A" 6, seq 4, five doubles 40,
  // 4 + 100 ranges 400, 4 + 100 intensities 400, trailer ("scanner_driver" 19, 16, tag 32) 67.
  EXPECT_NE(out.str().find("SCAN_A          21      10.00          19929  ssm.laser_scan_t"), std::string::npos) << out.str();
}

TEST(LogTools, CutExtractsATimeRangeAndRefusesOverwrite) {
  testing::TempDir dir;
  write_sample(dir / "s.lcm");
  const LogReader r(dir / "s.lcm");
  // [0.5, 1.0] s: scans 5..10 and RAW at 1.0 s.
  EXPECT_EQ(cut_log(r, 0.5, 1.0, dir / "cut.lcm"), 7u);
  const LogReader c(dir / "cut.lcm");
  ASSERT_EQ(c.size(), 7u);
  EXPECT_EQ(c.start_utime(), 10'500'000);
  EXPECT_EQ(c.end_utime(), 11'000'000);
  EXPECT_EQ(c.event(6).channel, "RAW");
  // Payloads are byte-identical to the source.
  const EventView a = r.event(r.lower_bound(10'500'000));
  EXPECT_TRUE(std::equal(a.data, a.data + a.size, c.event(0).data));
  EXPECT_THROW(cut_log(r, 0, 1, dir / "cut.lcm"), WriteError);
  EXPECT_EQ(cut_log(r, 0, 10, dir / "raw.lcm", ChannelFilter("RAW")), 3u);
}

TEST(LogTools, DigestIsPerEventAndPayloadSensitive) {
  EXPECT_EQ(payload_digest(nullptr, 0), 0xcbf29ce484222325ULL);  // FNV-1a offset basis
  const uint8_t a[] = {'a'};
  EXPECT_EQ(payload_digest(a, 1), 0xaf63dc4c8601ec8cULL);        // FNV-1a 64 of "a"
  testing::TempDir dir;
  write_sample(dir / "s.lcm");
  std::ostringstream out;
  EXPECT_EQ(digest_log(out, LogReader(dir / "s.lcm"), ChannelFilter("RAW")), 3u);
  const std::string line = out.str().substr(0, out.str().find('\n'));
  EXPECT_EQ(line.rfind("RAW 9 ", 0), 0u) << line;
  EXPECT_EQ(line.size(), 6u + 16u);
}

}  // namespace
}  // namespace ssm::logger
