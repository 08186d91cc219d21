#include "ssm/logger/log_reader.hpp"

#include <gtest/gtest.h>

#include <random>

#include "ssm/logger/log_select.hpp"
#include "test_util.hpp"

namespace ssm::logger {
namespace {

using testing::RawEvent;
using testing::TempDir;

// 30 events on three channels, 10 ms apart, payload i bytes of value i.
std::vector<RawEvent> sample_events() {
  std::vector<RawEvent> ev;
  const char* chans[] = {"SCAN_A", "TRACKS", "ROBOT_STATE"};
  for (int i = 0; i < 30; ++i)
    ev.push_back({chans[i % 3], 1'000'000'000 + 10'000LL * i, std::vector<uint8_t>(static_cast<std::size_t>(i), static_cast<uint8_t>(i))});
  return ev;
}

// Byte offset where each event starts, and the file size (+1 entry).
std::vector<uint64_t> offsets(const std::vector<RawEvent>& ev) {
  std::vector<uint64_t> off{0};
  for (const auto& e : ev) off.push_back(off.back() + kEventHeaderBytes + e.channel.size() + e.data.size());
  return off;
}

TEST(LogReader, IndexesEveryEventWithOffsetTimeAndChannel) {
  TempDir dir;
  const auto events = sample_events();
  testing::write_log(dir / "a.lcm", events);
  const LogReader r(dir / "a.lcm");
  const auto off = offsets(events);
  ASSERT_EQ(r.size(), 30u);
  EXPECT_EQ(r.file_bytes(), off.back());
  EXPECT_EQ(r.truncated_tail_bytes(), 0u);
  EXPECT_EQ(r.channels(), (std::vector<std::string>{"SCAN_A", "TRACKS", "ROBOT_STATE"}));
  EXPECT_TRUE(r.monotonic());
  EXPECT_EQ(r.start_utime(), 1'000'000'000);
  EXPECT_EQ(r.end_utime(), 1'000'290'000);
  EXPECT_DOUBLE_EQ(r.duration_s(), 0.29);
  for (std::size_t i = 0; i < 30; ++i) {
    const EventView e = r.event(i);
    EXPECT_EQ(r.index()[i].offset, off[i]);
    EXPECT_EQ(e.eventnum, static_cast<int64_t>(i));  // LCM numbers events from 0
    EXPECT_EQ(e.utime, events[i].utime);
    EXPECT_EQ(e.channel, events[i].channel);
    ASSERT_EQ(e.size, i);
    EXPECT_TRUE(std::equal(e.data, e.data + e.size, events[i].data.begin()));
  }
}

TEST(LogReader, SeeksBySecondsFromTheStart) {
  TempDir dir;
  testing::write_log(dir / "a.lcm", sample_events());
  const LogReader r(dir / "a.lcm");
  EXPECT_EQ(r.utime_at(0.0), 1'000'000'000);
  EXPECT_EQ(r.utime_at(0.125), 1'000'125'000);
  EXPECT_EQ(r.lower_bound(r.utime_at(0.125)), 13u);  // events at 0.12 s (12) and 0.13 s (13)
  EXPECT_EQ(r.lower_bound(r.utime_at(0.13)), 13u);
  EXPECT_EQ(r.lower_bound(r.utime_at(5.0)), 30u);
  EXPECT_EQ(r.utime_at(std::numeric_limits<double>::infinity()), std::numeric_limits<int64_t>::max());
  // [0.05, 0.1] s inclusive: events 5..10; with a filter only TRACKS (i % 3 == 1).
  std::vector<std::size_t> want{5, 6, 7, 8, 9, 10};
  EXPECT_EQ(select_events(r, 0.05, 0.1, ChannelFilter()), want);
  want = {7, 10};
  EXPECT_EQ(select_events(r, 0.05, 0.1, ChannelFilter("TRACKS")), want);
  EXPECT_TRUE(select_events(r, 0.301, 1.0, ChannelFilter()).empty());
}

TEST(LogReader, NonMonotonicLogsSeekByScanning) {
  TempDir dir;
  testing::write_log(dir / "a.lcm", {{"A", 300, {}}, {"A", 100, {}}, {"A", 200, {}}, {"A", 400, {}}});
  const LogReader r(dir / "a.lcm");
  EXPECT_FALSE(r.monotonic());
  EXPECT_EQ(r.lower_bound(150), 0u);  // first in file order with utime >= 150
  EXPECT_EQ(r.lower_bound(350), 3u);
  // Seconds count from the first event in the file (utime 300): [0, 100 us] holds 300 and 400.
  const std::vector<std::size_t> want{0, 3};
  EXPECT_EQ(select_events(r, 0.0, 0.0001, ChannelFilter()), want);
}

TEST(LogReader, TruncatedAtAnyByteReadsBackEveryWholeEvent) {
  TempDir dir;
  const auto events = sample_events();
  testing::write_log(dir / "a.lcm", events);
  const auto bytes = testing::read_bytes(dir / "a.lcm");
  const auto off = offsets(events);
  ASSERT_EQ(bytes.size(), off.back());
  for (std::size_t cut = 0; cut <= bytes.size(); ++cut) {
    testing::write_bytes(dir / "cut.lcm", std::vector<char>(bytes.begin(), bytes.begin() + static_cast<long>(cut)));
    const LogReader r(dir / "cut.lcm");
    // Whole events: those that end at or before the cut.
    const std::size_t whole = static_cast<std::size_t>(std::upper_bound(off.begin() + 1, off.end(), cut) - (off.begin() + 1));
    ASSERT_EQ(r.size(), whole) << "cut at " << cut;
    EXPECT_EQ(r.truncated_tail_bytes(), cut - off[whole]) << "cut at " << cut;
    if (whole) {
      EXPECT_EQ(r.event(whole - 1).size, whole - 1);
    }
  }
}

TEST(LogReader, GarbageIsRejectedNamingFileAndOffset) {
  TempDir dir;
  std::vector<char> junk(4096);
  std::mt19937 rng(42);
  for (char& c : junk) c = static_cast<char>(rng());
  junk[0] = 'x';  // never the magic by chance
  testing::write_bytes(dir / "junk.lcm", junk);
  try {
    LogReader r(dir / "junk.lcm");
    FAIL() << "garbage accepted";
  } catch (const LogError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find((dir / "junk.lcm").string()), std::string::npos) << what;
    EXPECT_NE(what.find("at byte offset 0 (not an LCM event log)"), std::string::npos) << what;
  }
  // Even 3 bytes of text are garbage, not a cut-off event.
  testing::write_bytes(dir / "short.lcm", {'a', 'b', 'c'});
  EXPECT_THROW(LogReader(dir / "short.lcm"), LogError);
}

TEST(LogReader, CorruptionAfterGoodEventsIsRejectedOrSalvaged) {
  TempDir dir;
  const auto events = sample_events();
  testing::write_log(dir / "a.lcm", events);
  auto bytes = testing::read_bytes(dir / "a.lcm");
  const auto off = offsets(events);
  bytes[off[7]] = 0;  // event 7's magic
  testing::write_bytes(dir / "bad.lcm", bytes);
  try {
    LogReader r(dir / "bad.lcm");
    FAIL();
  } catch (const LogError& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "bad.lcm").string() + ": bad event magic 0x00a1da01 at byte offset " +
                                         std::to_string(off[7]) + " (corrupt event after 7 good events)");
  }
  const LogReader salvaged(dir / "bad.lcm", LogReader::Options{true});
  EXPECT_EQ(salvaged.size(), 7u);
  EXPECT_FALSE(salvaged.corruption().empty());

  // An impossible channel length in an otherwise valid header.
  bytes = testing::read_bytes(dir / "a.lcm");
  bytes[off[3] + 20] = static_cast<char>(0x7f);
  testing::write_bytes(dir / "bad2.lcm", bytes);
  EXPECT_THROW(LogReader(dir / "bad2.lcm"), LogError);
}

TEST(LogReader, EmptyAndMissingFiles) {
  TempDir dir;
  testing::write_bytes(dir / "empty.lcm", {});
  const LogReader r(dir / "empty.lcm");
  EXPECT_TRUE(r.empty());
  EXPECT_EQ(r.duration_s(), 0.0);
  EXPECT_THROW(LogReader(dir / "missing.lcm"), LogError);
  EXPECT_THROW(LogReader(dir.path()), LogError);  // a directory
}

}  // namespace
}  // namespace ssm::logger
