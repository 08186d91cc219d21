#include "ssm/logger/recorder.hpp"

#include <gtest/gtest.h>

#include "common/health_test_util.hpp"
#include "ssm/logger/log_reader.hpp"
#include "test_messages.hpp"
#include "test_util.hpp"

namespace ssm::logger {
namespace {

using ssm::test::HealthSink;
using ssm::test::metric;

// A temporary directory, memq:// LCM, a manual clock and every HEALTH message.
class RecorderTest : public ::testing::Test {
 protected:
  void SetUp() override { lcm.subscribe("HEALTH", &HealthSink::on, &health); }
  void pump() {
    while (lcm.handleTimeout(0) > 0) {}
  }
  // Scans seq 0..n-1 on SCAN_A, each handled before the next.
  void publish_scans(int n) {
    for (int i = 0; i < n; ++i) {
      const auto scan = ssm::testing::make_scan(i, i, "A");
      lcm.publish("SCAN_A", &scan);
      pump();
    }
  }

  testing::TempDir dir;
  lcm::LCM lcm{"memq://"};
  common::ManualClock clock;
  HealthSink health;
};

TEST_F(RecorderTest, RecordsSelectedChannelsInOrderWithPayloadsIntact) {
  RecorderOptions opts;
  opts.output = dir / "rec.lcm";
  opts.channels = "SCAN_.*|TRACKS";
  opts.exclude = "SCAN_B";
  Recorder rec(lcm, clock, opts);
  std::vector<std::vector<uint8_t>> sent;
  for (int i = 0; i < 50; ++i) {
    const auto scan = ssm::testing::make_scan(i, i, "A");
    lcm.publish("SCAN_A", &scan);
    sent.push_back(testing::encode(scan));
    lcm.publish("SCAN_B", &scan);  // excluded
    const auto tracks = ssm::testing::make_track_list(i, i);
    lcm.publish("TRACKS", &tracks);
    sent.push_back(testing::encode(tracks));
    lcm.publish("OTHER", &tracks);  // not included
    pump();
  }
  rec.poll();  // first HEALTH
  pump();
  rec.stop();
  const RecorderStats s = rec.stats();
  EXPECT_EQ(s.received, 100u);
  EXPECT_EQ(s.filtered, 100u + 1u);  // SCAN_B, OTHER, and our own HEALTH
  EXPECT_EQ(s.written, 100u);
  EXPECT_EQ(s.dropped, 0u);
  ASSERT_EQ(health.got.size(), 1u);
  EXPECT_EQ(health.got[0].process, "ssm_logger");
  EXPECT_EQ(metric(health.got[0], "received"), 100.0);
  EXPECT_EQ(metric(health.got[0], "dropped"), 0.0);
  EXPECT_GE(metric(health.got[0], "queue_depth"), 0.0);

  const LogReader r(dir / "rec.lcm");
  ASSERT_EQ(r.size(), 100u);
  for (std::size_t i = 0; i < r.size(); ++i) {
    const EventView e = r.event(i);
    EXPECT_EQ(e.channel, i % 2 ? "TRACKS" : "SCAN_A");
    ASSERT_EQ(e.size, sent[i].size());
    EXPECT_TRUE(std::equal(e.data, e.data + e.size, sent[i].begin())) << i;
  }
}

TEST_F(RecorderTest, RefusesAnExistingFile) {
  testing::write_bytes(dir / "old.lcm", {'o', 'l', 'd'});
  RecorderOptions opts;
  opts.output = dir / "old.lcm";
  EXPECT_THROW(Recorder(lcm, clock, opts), WriteError);
  EXPECT_EQ(testing::read_bytes(dir / "old.lcm").size(), 3u);
}

TEST_F(RecorderTest, SplitsIntoParts) {
  RecorderOptions opts;
  opts.output = dir / "split.lcm";
  opts.split_bytes = 30'000;  // about 3 scans (8.7 kB each) per part
  opts.exclude = "HEALTH";
  {
    Recorder rec(lcm, clock, opts);
    publish_scans(10);
    rec.stop();
    EXPECT_EQ(rec.stats().parts, 4);
  }
  std::size_t total = 0;
  for (int part = 1; part <= 4; ++part) total += LogReader(part_path(opts.output, true, part)).size();
  EXPECT_EQ(total, 10u);
  EXPECT_EQ(LogReader(dir / "split.lcm.0001").size(), 3u);
}

TEST_F(RecorderTest, AFailedSplitKeepsRecordingAndIsReported) {
  testing::write_bytes(dir / "split.lcm.0002", {'x'});  // blocks the second part
  RecorderOptions opts;
  opts.output = dir / "split.lcm";
  opts.split_bytes = 30'000;
  opts.exclude = "HEALTH";
  Recorder rec(lcm, clock, opts);
  publish_scans(10);
  rec.stop();
  rec.poll();
  pump();
  EXPECT_TRUE(rec.stats().rotation_failed);
  EXPECT_EQ(rec.stats().written, 10u);
  EXPECT_EQ(LogReader(dir / "split.lcm.0001").size(), 10u);
  EXPECT_EQ(testing::read_bytes(dir / "split.lcm.0002").size(), 1u);
  ASSERT_EQ(health.got.size(), 1u);
  EXPECT_EQ(health.got[0].level, ssm::health_t::LEVEL_WARN);
  EXPECT_EQ(metric(health.got[0], "rotation_failed"), 1.0);
}

TEST_F(RecorderTest, RecordsButCountsShortAndUnknownPayloads) {
  RecorderOptions opts;
  opts.output = dir / "foreign.lcm";
  opts.exclude = "HEALTH";
  Recorder rec(lcm, clock, opts);
  const uint8_t unknown[12] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  const uint8_t short_payload[3] = {1, 2, 3};
  const auto scan = ssm::testing::make_scan(1, 1, "A");
  lcm.publish("FOREIGN", unknown, sizeof unknown);
  lcm.publish("SHORT", short_payload, sizeof short_payload);
  lcm.publish("SHORT", short_payload, 0);
  lcm.publish("SCAN_A", &scan);
  pump();
  rec.poll();
  pump();
  rec.stop();
  const RecorderStats s = rec.stats();
  EXPECT_EQ(s.written, 4u);  // a log keeps what was on the wire
  EXPECT_EQ(s.decode_errors, 2u);
  EXPECT_EQ(s.unknown_type, 1u);
  ASSERT_EQ(health.got.size(), 1u);
  EXPECT_EQ(metric(health.got[0], "decode_errors"), 2.0);
  EXPECT_EQ(metric(health.got[0], "unknown_type"), 1.0);
  EXPECT_EQ(LogReader(dir / "foreign.lcm").size(), 4u);
}

}  // namespace
}  // namespace ssm::logger
