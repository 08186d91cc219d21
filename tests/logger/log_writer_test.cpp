#include "ssm/logger/log_writer.hpp"

#include <gtest/gtest.h>

#include "ssm/logger/log_reader.hpp"
#include "test_util.hpp"

namespace ssm::logger {
namespace {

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

}  // namespace
}  // namespace ssm::logger

namespace ssm::logger {
namespace {

TEST(LogWriter, ARotationThatFailsKeepsWritingTheCurrentPart) {
  testing::TempDir dir;
  testing::write_bytes(dir / "s.lcm.0002", {'x'});
  const std::vector<uint8_t> payload(72, 9);
  LogWriter w(dir / "s.lcm", 150);
  for (int i = 0; i < 4; ++i) w.write("SCAN", i, payload.data(), payload.size());
  EXPECT_EQ(w.parts(), 1);
  EXPECT_NE(w.rotation_error().find("s.lcm.0002: exists"), std::string::npos) << w.rotation_error();
  w.flush();
  EXPECT_EQ(LogReader(dir / "s.lcm.0001").size(), 4u);
}

}  // namespace
}  // namespace ssm::logger
