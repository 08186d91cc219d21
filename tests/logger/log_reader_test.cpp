#include "ssm/logger/log_reader.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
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
    EXPECT_EQ(e.channel_id, static_cast<uint32_t>(i % 3));
    // As in the file, the payload follows the channel name in memory.
    EXPECT_EQ(reinterpret_cast<const uint8_t*>(e.channel.data()) + e.channel.size(), e.data);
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

// ---- LogStream: the same events, tail and errors as LogReader ----

// Every event of a stream, with its bytes copied out (they live in recycled chunks).
struct Streamed {
  std::vector<EventView> events;
  std::vector<std::vector<uint8_t>> payloads;
};
Streamed stream_all(LogStream& s) {
  Streamed out;
  EventView ev;
  while (s.next(ev)) {
    out.events.push_back(ev);
    out.payloads.emplace_back(ev.data, ev.data + ev.size);
  }
  return out;
}

// Channel names of events crossing chunk boundaries; one event larger than a chunk.
std::vector<RawEvent> chunky_events() {
  std::vector<RawEvent> ev;
  for (int k = 0; k < 300; ++k) {
    const std::size_t n = k == 150 ? 10000 : static_cast<std::size_t>(k * 7 % 900);
    std::vector<uint8_t> p(n);
    for (std::size_t i = 0; i < n; ++i) p[i] = static_cast<uint8_t>(i + k);
    ev.push_back({k % 3 ? "A" : "CHANNEL_B", 1'000'000 + k, p});
  }
  return ev;
}

TEST(LogStream, SameEventsAsLogReaderWithTheSmallestChunks) {
  TempDir dir;
  const auto events = chunky_events();
  testing::write_log(dir / "a.lcm", events);
  const LogReader ref(dir / "a.lcm");
  LogStream s(dir / "a.lcm", LogStream::Options{false, 4096});
  int released = 0;
  s.on_chunk_release([&] { ++released; });
  const Streamed got = stream_all(s);
  ASSERT_EQ(got.events.size(), events.size());
  for (std::size_t i = 0; i < events.size(); ++i) {
    const EventView& e = got.events[i];
    const EventView r = ref.event(i);
    EXPECT_EQ(e.eventnum, static_cast<int64_t>(i));
    EXPECT_EQ(e.utime, events[i].utime);
    EXPECT_EQ(e.offset, r.offset);
    EXPECT_EQ(e.channel_id, r.channel_id);
    EXPECT_EQ(got.payloads[i], events[i].data) << i;
  }
  EXPECT_EQ(s.channels(), (std::vector<std::string>{"CHANNEL_B", "A"}));
  EXPECT_EQ(s.events(), events.size());
  EXPECT_EQ(s.next_offset(), ref.file_bytes());
  EXPECT_EQ(s.file_bytes(), ref.file_bytes());
  EXPECT_EQ(s.truncated_tail_bytes(), 0u);
  EXPECT_TRUE(s.corruption().empty());
  // 4 KB chunks (more for the 10 kB event) over a ~150 KB file: a release per refill.
  EXPECT_GE(released, static_cast<int>(ref.file_bytes() / 8192));
  EventView ev;
  EXPECT_FALSE(s.next(ev));   // and stays at the end
}

TEST(LogStream, AnEventStaysValidUntilItsChunkIsReleased) {
  TempDir dir;
  const auto events = chunky_events();
  testing::write_log(dir / "a.lcm", events);
  LogStream s(dir / "a.lcm", LogStream::Options{false, 4096});
  // What a borrowing writer does: keep pointers, check them at each release.
  std::vector<std::pair<EventView, std::size_t>> held;   // event, index
  std::size_t checked = 0;
  s.on_chunk_release([&] {
    for (const auto& [e, i] : held) {
      ASSERT_EQ(e.size, events[i].data.size());
      EXPECT_EQ(0, std::memcmp(e.data, events[i].data.data(), e.size)) << i;
      EXPECT_EQ(e.channel, events[i].channel);
    }
    checked += held.size();
    held.clear();
  });
  EventView ev;
  for (std::size_t i = 0; s.next(ev); ++i) held.emplace_back(ev, i);
  EXPECT_EQ(checked + held.size(), events.size());
  EXPECT_GT(checked, events.size() / 2);
}

TEST(LogStream, TruncatedAtAnyByteReadsEveryWholeEventAndCountsTheTail) {
  TempDir dir;
  const auto events = sample_events();
  testing::write_log(dir / "a.lcm", events);
  const auto bytes = testing::read_bytes(dir / "a.lcm");
  const auto off = offsets(events);
  for (std::size_t cut = 0; cut <= bytes.size(); ++cut) {
    testing::write_bytes(dir / "cut.lcm", std::vector<char>(bytes.begin(), bytes.begin() + static_cast<long>(cut)));
    LogStream s(dir / "cut.lcm", LogStream::Options{false, 4096});
    const std::size_t whole = static_cast<std::size_t>(std::upper_bound(off.begin() + 1, off.end(), cut) - (off.begin() + 1));
    ASSERT_EQ(stream_all(s).events.size(), whole) << "cut at " << cut;
    EXPECT_EQ(s.truncated_tail_bytes(), cut - off[whole]) << "cut at " << cut;
  }
}

TEST(LogStream, AnEventLongerThanTheFileIsACutOffTailNotAnAllocation) {
  TempDir dir;
  testing::write_log(dir / "a.lcm", {{"A", 1, {1, 2, 3}}, {"B", 2, std::vector<uint8_t>(100, 7)}});
  auto bytes = testing::read_bytes(dir / "a.lcm");
  // Event 1's payload length says 2^30 - 1 bytes (the largest valid); the file has 100.
  const std::size_t second = kEventHeaderBytes + 1 + 3;
  bytes[second + 24] = 0x3f;
  bytes[second + 25] = bytes[second + 26] = bytes[second + 27] = static_cast<char>(0xff);
  testing::write_bytes(dir / "long.lcm", bytes);
  LogStream s(dir / "long.lcm");
  EXPECT_EQ(stream_all(s).events.size(), 1u);
  EXPECT_EQ(s.truncated_tail_bytes(), bytes.size() - second);
  const LogReader r(dir / "long.lcm");
  EXPECT_EQ(r.size(), 1u);
  EXPECT_EQ(r.truncated_tail_bytes(), bytes.size() - second);
}

TEST(LogStream, CorruptFilesGiveLogReadersErrorOrAreSalvaged) {
  TempDir dir;
  const auto events = chunky_events();
  testing::write_log(dir / "a.lcm", events);
  const LogReader ref(dir / "a.lcm");
  auto bytes = testing::read_bytes(dir / "a.lcm");
  bytes[ref.event(100).offset] ^= 0x55;   // event 100's magic, in the 5th of 4 KB chunks or later
  testing::write_bytes(dir / "bad.lcm", bytes);
  testing::write_bytes(dir / "text.lcm", {'h', 'e', 'l', 'l', 'o'});
  const std::string want_bad = (dir / "bad.lcm").string() + ": bad event magic 0xb8a1da01 at byte offset " +
                               std::to_string(ref.event(100).offset) + " (corrupt event after 100 good events)";
  const std::string want_text =
      (dir / "text.lcm").string() + ": bad event magic 0x68656c6c at byte offset 0 (not an LCM event log)";
  for (const auto& [file, want] : {std::pair{"bad.lcm", want_bad}, std::pair{"text.lcm", want_text}}) {
    std::string got_reader, got_stream;
    try {
      LogReader r(dir / file);
    } catch (const LogError& e) {
      got_reader = e.what();
    }
    try {
      LogStream s(dir / file, LogStream::Options{false, 4096});
      stream_all(s);
    } catch (const LogError& e) {
      got_stream = e.what();
    }
    EXPECT_EQ(got_reader, want) << file;
    EXPECT_EQ(got_stream, want) << file;
  }
  // Salvaged: the 100 good events, then the end, with the same message.
  LogStream s(dir / "bad.lcm", LogStream::Options{true, 4096});
  EXPECT_EQ(stream_all(s).events.size(), 100u);
  EXPECT_EQ(s.corruption(), want_bad);
  EventView ev;
  EXPECT_FALSE(s.next(ev));
  EXPECT_EQ(LogReader(dir / "bad.lcm", LogReader::Options{true}).corruption(), want_bad);
}

TEST(LogStream, EmptyMissingAndNotAFile) {
  TempDir dir;
  testing::write_bytes(dir / "empty.lcm", {});
  LogStream s(dir / "empty.lcm");
  EventView ev;
  EXPECT_FALSE(s.next(ev));
  EXPECT_EQ(s.truncated_tail_bytes(), 0u);
  try {
    LogStream m(dir / "missing.lcm");
    FAIL();
  } catch (const LogError& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "missing.lcm").string() + ": cannot open: No such file or directory");
  }
  EXPECT_THROW(LogStream(dir.path()), LogError);
}

TEST(LogStream, ReadsTheFileAsItWasWhenOpened) {
  TempDir dir;
  const auto events = sample_events();
  testing::write_log(dir / "a.lcm", events);
  LogStream s(dir / "a.lcm");
  // A recorder appends after the stream opened the file: not read.
  std::ofstream(dir / "a.lcm", std::ios::binary | std::ios::app) << std::string(500, 'x');
  EXPECT_EQ(stream_all(s).events.size(), events.size());
  EXPECT_EQ(s.truncated_tail_bytes(), 0u);
}

}  // namespace
}  // namespace ssm::logger
