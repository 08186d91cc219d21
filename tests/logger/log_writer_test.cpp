#include "ssm/logger/log_writer.hpp"

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>
#include <sys/resource.h>

#include <csignal>
#include <cstring>

#include "ssm/health_t.hpp"
#include "ssm/logger/log_reader.hpp"
#include "test_util.hpp"

namespace ssm::logger {
namespace {

using testing::RawEvent;
using testing::TempDir;

TEST(LogWriter, WritesAFileLcmLogFileReads) {
  TempDir dir;
  {
    LogWriter w(dir / "a.lcm");
    const uint8_t payload[] = {1, 2, 3};
    w.write("CH", 42, payload, 3);
    w.write("OTHER", 43, payload, 0);
    EXPECT_EQ(w.events(), 2u);
    EXPECT_EQ(w.bytes(), (28u + 2 + 3) + (28u + 5));
  }
  lcm::LogFile f((dir / "a.lcm").string(), "r");  // LCM's own reader
  ASSERT_TRUE(f.good());
  const lcm::LogEvent* e = f.readNextEvent();
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->channel, "CH");
  EXPECT_EQ(e->timestamp, 42);
  ASSERT_EQ(e->datalen, 3);
  EXPECT_EQ(static_cast<const uint8_t*>(e->data)[2], 3);
  e = f.readNextEvent();
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->eventnum, 1);
  EXPECT_EQ(e->channel, "OTHER");
  EXPECT_EQ(f.readNextEvent(), nullptr);
}

TEST(LogWriter, RefusesToOverwrite) {
  TempDir dir;
  testing::write_bytes(dir / "exists.lcm", {'k', 'e', 'e', 'p'});
  try {
    LogWriter w(dir / "exists.lcm");
    FAIL();
  } catch (const WriteError& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "exists.lcm").string() + ": exists; refusing to overwrite it");
  }
  EXPECT_EQ(testing::read_bytes(dir / "exists.lcm").size(), 4u);  // untouched
  EXPECT_THROW(LogWriter(dir / "no_such_dir" / "a.lcm"), WriteError);
}

TEST(LogWriter, SplitsIntoNumberedPartsOfWholeEvents) {
  TempDir dir;
  const std::vector<uint8_t> payload(72, 9);  // 28 + 4 + 72 = 104 bytes per event on channel "SCAN"
  {
    LogWriter w(dir / "s.lcm", 250);  // two events fit (208), a third would not (312)
    for (int i = 0; i < 5; ++i) w.write("SCAN", i, payload.data(), payload.size());
    EXPECT_EQ(w.parts(), 3);
    EXPECT_EQ(w.current_path(), dir / "s.lcm.0003");
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "s.lcm"));
  EXPECT_EQ(std::filesystem::file_size(dir / "s.lcm.0001"), 208u);
  EXPECT_EQ(std::filesystem::file_size(dir / "s.lcm.0002"), 208u);
  EXPECT_EQ(std::filesystem::file_size(dir / "s.lcm.0003"), 104u);
  const LogReader part2(dir / "s.lcm.0002");
  ASSERT_EQ(part2.size(), 2u);
  EXPECT_EQ(part2.event(0).utime, 2);
  EXPECT_EQ(part2.event(0).eventnum, 0);  // each part numbers its events from 0
  // An event bigger than the split size still gets written, alone.
  LogWriter big(dir / "b.lcm", 50);
  big.write("SCAN", 0, payload.data(), payload.size());
  big.write("SCAN", 1, payload.data(), payload.size());
  EXPECT_EQ(big.parts(), 2);
}

TEST(LogWriter, SplitRefusesExistingParts) {
  TempDir dir;
  testing::write_bytes(dir / "s.lcm.0001", {'x'});
  EXPECT_THROW(LogWriter(dir / "s.lcm", 1000), WriteError);
  EXPECT_EQ(part_path("/x/f.lcm", true, 12), std::filesystem::path("/x/f.lcm.0012"));
  EXPECT_EQ(part_path("/x/f.lcm", false, 1), std::filesystem::path("/x/f.lcm"));
}

TEST(LogWriter, ARotationThatFailsKeepsWritingTheCurrentPart) {
  TempDir dir;
  testing::write_bytes(dir / "s.lcm.0002", {'x'});
  const std::vector<uint8_t> payload(72, 9);
  LogWriter w(dir / "s.lcm", 150);
  for (int i = 0; i < 4; ++i) w.write("SCAN", i, payload.data(), payload.size());
  EXPECT_EQ(w.parts(), 1);
  EXPECT_NE(w.rotation_error().find("s.lcm.0002: exists"), std::string::npos) << w.rotation_error();
  w.flush();
  EXPECT_EQ(LogReader(dir / "s.lcm.0001").size(), 4u);
}

// Events of every size class: empty, small, larger than a small buffer.
std::vector<RawEvent> mixed_events() {
  std::vector<RawEvent> ev;
  for (int i = 0; i < 40; ++i) {
    const std::size_t n = i % 10 == 0 ? 0 : (i % 7 == 0 ? 5000 : static_cast<std::size_t>(i * 13));
    std::vector<uint8_t> p(n);
    for (std::size_t k = 0; k < n; ++k) p[k] = static_cast<uint8_t>(k * 31 + i);
    ev.push_back({i % 2 ? "SCAN_left" : "SSM_STATUS", 1'700'000'000'000'000 + 1000LL * i, p});
  }
  return ev;
}

// The events as a log file would hold them: header, channel, payload.
std::vector<uint8_t> as_in_file(const RawEvent& e) {
  std::vector<uint8_t> b(e.channel.begin(), e.channel.end());
  b.insert(b.end(), e.data.begin(), e.data.end());
  return b;
}

TEST(LogWriter, CopiedBorrowedAndEncodedEventsAreTheBytesLcmLogFileWrites) {
  TempDir dir;
  auto events = mixed_events();
  ssm::health_t h{};
  h.utime = 42;
  h.process = "ssm_logger";
  h.nmetrics = 0;
  events.push_back({"HEALTH", 1'700'000'000'100'000, testing::encode(h)});
  testing::write_log(dir / "lcm.lcm", events);   // LCM's own writer
  const auto want = testing::read_bytes(dir / "lcm.lcm");
  // Borrowed events from memory laid out as in a log (channel, then payload)
  // and from a separate channel string; a buffer smaller than some events.
  std::vector<std::vector<uint8_t>> in_file;
  for (const auto& e : events) in_file.push_back(as_in_file(e));
  for (const std::size_t buffer : {std::size_t{100}, std::size_t{64} << 10}) {
    const auto path = dir / ("ours_" + std::to_string(buffer) + ".lcm");
    LogWriter::Options o;
    o.buffer_bytes = buffer;
    LogWriter w(path, o);
    for (std::size_t i = 0; i + 1 < events.size(); ++i) {
      const RawEvent& e = events[i];
      const std::string_view chan(reinterpret_cast<const char*>(in_file[i].data()), e.channel.size());
      if (i % 3 == 0)
        w.write(e.channel, e.utime, e.data.data(), e.data.size());
      else if (i % 3 == 1)
        w.write_borrowed(chan, e.utime, in_file[i].data() + chan.size(), e.data.size());
      else
        w.write_borrowed(e.channel, e.utime, e.data.data(), e.data.size());
    }
    w.write_message("HEALTH", events.back().utime, h);
    EXPECT_EQ(w.events(), events.size());
    EXPECT_EQ(w.bytes(), want.size());
    w.close();
    EXPECT_EQ(testing::read_bytes(path), want) << "buffer " << buffer;
  }
}

TEST(LogWriter, BufferedEventsAreInTheFileAfterFlush) {
  TempDir dir;
  LogWriter w(dir / "a.lcm");   // 64 KB buffer
  const uint8_t payload[100] = {};
  w.write("CH", 1, payload, sizeof payload);
  EXPECT_EQ(w.buffered_bytes(), 28u + 2 + 100);
  EXPECT_EQ(std::filesystem::file_size(dir / "a.lcm"), 0u);
  w.flush();
  EXPECT_EQ(w.buffered_bytes(), 0u);
  EXPECT_EQ(std::filesystem::file_size(dir / "a.lcm"), 130u);
  EXPECT_EQ(LogReader(dir / "a.lcm").size(), 1u);
  // A full buffer goes out by itself.
  const std::vector<uint8_t> big(70'000, 1);
  w.write("CH", 2, big.data(), big.size());
  EXPECT_EQ(w.buffered_bytes(), 0u);
  EXPECT_EQ(std::filesystem::file_size(dir / "a.lcm"), 130u + 28 + 2 + 70'000);
  w.close();
  w.close();   // once is enough
  EXPECT_THROW(w.write("CH", 3, payload, 1), WriteError);
}

TEST(LogWriter, RefusesEventsAReaderWouldCallCorrupt) {
  TempDir dir;
  LogWriter w(dir / "a.lcm");
  const uint8_t b = 0;
  EXPECT_THROW(w.write("", 1, &b, 1), WriteError);
  EXPECT_THROW(w.write(std::string_view("A\0B", 3), 1, &b, 1), WriteError);
  EXPECT_THROW(w.write(std::string(1025, 'c'), 1, &b, 1), WriteError);
  w.write(std::string(1024, 'c'), 1, &b, 1);
  w.close();
  EXPECT_EQ(LogReader(dir / "a.lcm").size(), 1u);
}

// A file size limit stands in for a full disk (writes fail with EFBIG).
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    ::getrlimit(RLIMIT_FSIZE, &saved_);
    old_handler_ = std::signal(SIGXFSZ, SIG_IGN);
    set(bytes);
  }
  ~FileSizeLimit() {
    ::setrlimit(RLIMIT_FSIZE, &saved_);
    std::signal(SIGXFSZ, old_handler_);
  }
  void set(rlim_t bytes) {
    rlimit r = saved_;
    r.rlim_cur = bytes;
    ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &r), 0);
  }
  void lift() { ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &saved_), 0); }

 private:
  rlimit saved_{};
  void (*old_handler_)(int) = SIG_DFL;
};

TEST(LogWriter, ADiskThatRefusesLosesNothingTakenAndTheFileStaysAPrefix) {
  TempDir dir;
  const auto events = mixed_events();
  testing::write_log(dir / "want.lcm", events);
  const auto want = testing::read_bytes(dir / "want.lcm");
  std::vector<std::vector<uint8_t>> borrowed;
  for (const auto& e : events) borrowed.push_back(e.data);
  {
    LogWriter::Options o;
    o.buffer_bytes = 1000;
    LogWriter w(dir / "a.lcm", o);
    FileSizeLimit limit(10'000);   // in the middle of an event
    for (std::size_t i = 0; i < events.size(); ++i)
      w.write_borrowed(events[i].channel, events[i].utime, borrowed[i].data(), borrowed[i].size());
    try {
      w.flush();
      FAIL() << "the limit did not bite";
    } catch (const WriteError& e) {
      EXPECT_EQ(std::string(e.what()), (dir / "a.lcm").string() + ": write failed: File too large");
    }
    // The file is the start of the log (cut inside an event, as a crash would leave it).
    auto on_disk = testing::read_bytes(dir / "a.lcm");
    ASSERT_EQ(on_disk.size(), 10'000u);
    EXPECT_TRUE(std::equal(on_disk.begin(), on_disk.end(), want.begin()));
    EXPECT_EQ(w.buffered_bytes(), want.size() - 10'000);
    // Borrowed memory may be reused once flush() returned, even by an exception.
    for (auto& b : borrowed) std::fill(b.begin(), b.end(), 0xEE);
    limit.lift();
    w.flush();
    EXPECT_EQ(w.buffered_bytes(), 0u);
  }
  EXPECT_EQ(testing::read_bytes(dir / "a.lcm"), want);
}

TEST(LogWriter, BeyondTheBacklogBoundANewEventIsRefusedAndOnlyItIsMissing) {
  TempDir dir;
  const std::vector<uint8_t> payload(972, 5);   // 28 + 2 + 972 = 1002 bytes per event
  {
    LogWriter::Options o;
    o.buffer_bytes = 1;   // every event tries to go out at once
    o.max_buffer_bytes = 3000;
    LogWriter w(dir / "a.lcm", o);
    FileSizeLimit limit(0);
    w.write("CH", 1, payload.data(), payload.size());
    w.write("CH", 2, payload.data(), payload.size());
    w.write("CH", 3, payload.data(), payload.size());   // 3006 bytes wait now
    try {
      w.write("CH", 4, payload.data(), payload.size());
      FAIL() << "the event was taken";
    } catch (const WriteError& e) {
      EXPECT_EQ(std::string(e.what()), (dir / "a.lcm").string() +
                                           ": write failed: File too large; 3006 bytes wait: event on CH dropped");
    }
    EXPECT_EQ(w.events(), 3u);
    limit.lift();
    w.write("CH", 5, payload.data(), payload.size());
    w.close();
  }
  const LogReader r(dir / "a.lcm");
  ASSERT_EQ(r.size(), 4u);
  EXPECT_EQ(r.event(2).utime, 3);
  EXPECT_EQ(r.event(3).utime, 5);
  EXPECT_EQ(r.event(3).eventnum, 3);
}

}  // namespace
}  // namespace ssm::logger
