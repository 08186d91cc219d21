// ssm_replay --resign: a re-signed message verifies with the key, has a
// sender_seq above the recorded one and its stamps moved to the replay's
// time; without --resign the recorded bytes go out unchanged.
#include "ssm/logger/resign.hpp"

#include <gtest/gtest.h>

#include "ssm/common/signed_channel.hpp"
#include "ssm/logger/replayer.hpp"
#include "auth_test_keys.hpp"
#include "test_messages.hpp"
#include "test_util.hpp"

namespace ssm::logger {
namespace {

using testing::key_of;

template <typename Msg>
Msg decode(const std::vector<uint8_t>& bytes) {
  Msg m;
  EXPECT_EQ(m.decode(bytes.data(), 0, static_cast<int>(bytes.size())), static_cast<int>(bytes.size()));
  return m;
}

TEST(ReplayTimeMap, ShiftsAtSpeedOneScalesOtherwise) {
  const ReplayTimeMap one{1'000'000, 9'000'000, 1.0};
  EXPECT_EQ(one.apply(1'000'000), 9'000'000);
  EXPECT_EQ(one.apply(1'250'000), 9'250'000);
  EXPECT_EQ(one.apply(999'900), 8'999'900);  // a measurement just before the first event
  const ReplayTimeMap twice{1'000'000, 9'000'000, 2.0};
  EXPECT_EQ(twice.apply(1'250'000), 9'125'000);
  const ReplayTimeMap fast{1'000'000, 9'000'000, 0.0};
  EXPECT_EQ(fast.apply(1'250'000), 9'250'000);  // as fast as possible: shifted only
}

TEST(Resigner, FreshTrailerMovedStampsValidTag) {
  const core::AuthKey old_key = key_of(0x11), bench_key = key_of(0x22);
  // Recorded: a track list signed long ago by "tracker" with seq 5000.
  auto recorded = ssm::testing::make_track_list(1'700'000'000'000'000, 3, 1);
  common::MessageSigner tracker("tracker", old_key, 4999);
  tracker.sign(recorded, 1'700'000'000'000'040);
  const std::vector<uint8_t> bytes = tracker.bytes();
  ASSERT_EQ(recorded.sender_seq, 5000);

  const int64_t startup_us = 1'800'000'000'000'000;
  Resigner r(bench_key, startup_us);
  // The log's first event was received at ...000'010; the replay plays it at 1.8e15 + 1 s.
  const ReplayTimeMap map{1'700'000'000'000'010, startup_us + 1'000'000, 1.0};
  const int64_t now = startup_us + 1'000'500;
  ASSERT_EQ(r.resign(bytes.data(), bytes.size(), map, now), Resigner::Result::kResigned);
  const auto& out = r.bytes();
  const std::array<core::AuthKey, 1> bench{bench_key}, old{old_key};
  EXPECT_EQ(common::check_bytes(out.data(), out.size(), bench), core::TagCheck::kValid);
  EXPECT_EQ(common::check_bytes(out.data(), out.size(), old), core::TagCheck::kInvalid);

  const auto m = decode<track_list_t>(out);
  EXPECT_EQ(m.sender, "tracker");                 // as recorded
  EXPECT_EQ(m.sender_seq, startup_us + 1);        // above the recorded 5000
  EXPECT_GT(m.sender_seq, recorded.sender_seq);
  EXPECT_EQ(m.sent_utime, now);
  const int64_t shift = startup_us + 1'000'000 - 1'700'000'000'000'010;
  EXPECT_EQ(m.utime, 1'700'000'000'000'000 + shift);
  ASSERT_EQ(m.scan_utimes.size(), 2u);
  EXPECT_EQ(m.scan_utimes[0], 1'700'000'000'000'000 - 100 + shift);
  EXPECT_EQ(m.scan_utimes[1], 1'700'000'000'000'000 + shift);
  EXPECT_EQ(m.processing_time_us, recorded.processing_time_us);  // a duration: kept
  EXPECT_EQ(m.tracks[0].x_m, recorded.tracks[0].x_m);

  // The same sender again: the next seq; another sender starts its own count.
  ASSERT_EQ(r.resign(bytes.data(), bytes.size(), map, now), Resigner::Result::kResigned);
  EXPECT_EQ(decode<track_list_t>(r.bytes()).sender_seq, startup_us + 2);
  const auto scan = testing::encode(ssm::testing::make_scan(1'700'000'000'000'005, 9, "A", 10));
  ASSERT_EQ(r.resign(scan.data(), scan.size(), map, now), Resigner::Result::kResigned);
  const auto s = decode<laser_scan_t>(r.bytes());
  EXPECT_EQ(s.sender, "scanner_driver");
  EXPECT_EQ(s.sender_seq, startup_us + 1);
  EXPECT_EQ(s.utime, 1'700'000'000'000'005 + shift);
  EXPECT_EQ(s.device_utime, 1000 + 5000 * 9);  // the scanner's own clock: kept
  EXPECT_EQ(r.last_seq("tracker"), startup_us + 2);
  EXPECT_EQ(r.last_seq("nobody"), startup_us);
}

TEST(Resigner, EverySignedTypeOtherTypesUntouched) {
  Resigner r(key_of(0x33), 1000);
  const ReplayTimeMap map{0, 500, 1.0};
  const std::array<core::AuthKey, 1> keys{key_of(0x33)};
  const auto check = [&](const std::vector<uint8_t>& bytes) {
    ASSERT_EQ(r.resign(bytes.data(), bytes.size(), map, 777), Resigner::Result::kResigned);
    EXPECT_EQ(common::check_bytes(r.bytes().data(), r.bytes().size(), keys), core::TagCheck::kValid);
  };
  check(testing::encode(ssm::testing::make_occlusion(100)));
  EXPECT_EQ(decode<occlusion_map_t>(r.bytes()).utime, 600);
  check(testing::encode(ssm::testing::make_robot_state(100, 4)));
  EXPECT_EQ(decode<robot_state_t>(r.bytes()).utime, 600);
  EXPECT_EQ(decode<robot_state_t>(r.bytes()).controller_utime, 100 - 1'700'000'000'000'000LL);  // controller clock
  check(testing::encode(ssm::testing::make_robot_circles(100)));
  EXPECT_EQ(decode<robot_circles_t>(r.bytes()).utime, 600);
  check(testing::encode(ssm::testing::make_command(100, 7)));
  const auto c = decode<ssm_command_t>(r.bytes());
  EXPECT_EQ(c.utime, 600);
  EXPECT_EQ(c.sent_utime, 777);
  EXPECT_EQ(c.sender_seq, 1001);
  EXPECT_EQ(c.reason, "human \"3\" within 1.2 m\n");

  const auto status = testing::encode(ssm::testing::make_status(100));
  EXPECT_EQ(r.resign(status.data(), status.size(), map, 777), Resigner::Result::kNotSigned);
  const std::vector<uint8_t> tiny{1, 2, 3};
  EXPECT_EQ(r.resign(tiny.data(), tiny.size(), map, 777), Resigner::Result::kNotSigned);
  auto cut = testing::encode(ssm::testing::make_scan(100, 1, "A", 10));
  cut.resize(cut.size() - 40);
  EXPECT_EQ(r.resign(cut.data(), cut.size(), map, 777), Resigner::Result::kDecodeError);
}

// The Replayer over memq://: with and without --resign.
struct Sink {
  std::vector<std::vector<uint8_t>> got;
  void on(const lcm::ReceiveBuffer* rb, const std::string&) {
    const auto* p = static_cast<const uint8_t*>(rb->data);
    got.emplace_back(p, p + rb->data_size);
  }
};

class ReplayResignTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // Two commands recorded 50 ms apart, signed by the monitor at the time
    // (seqs 41, 42), and a status message (no trailer).
    common::MessageSigner monitor("ssm_monitor", old_key, 40);
    for (int i = 0; i < 2; ++i) {
      auto m = ssm::testing::make_command(t_log + 50'000 * i - 300, 0);
      monitor.sign(m, t_log + 50'000 * i - 200);
      recorded.push_back(monitor.bytes());
      events.push_back({"SSM_COMMAND", t_log + 50'000 * i, monitor.bytes()});
    }
    recorded.push_back(testing::encode(ssm::testing::make_status(t_log)));
    events.push_back({"SSM_STATUS", t_log + 60'000, recorded.back()});
    testing::write_log(dir / "cmd.lcm", events);
    reader = std::make_unique<LogReader>(dir / "cmd.lcm");
    lcm.subscribe("SSM_.*", &Sink::on, &sink);
  }
  void play(Replayer& r) {
    while (r.step()) clock.advance_us(10'000);
    while (lcm.handleTimeout(0) > 0) {}
  }

  const int64_t t_log = 1'700'000'000'000'000;
  const core::AuthKey old_key = key_of(0x44), bench_key = key_of(0x55);
  std::vector<std::vector<uint8_t>> recorded;
  std::vector<testing::RawEvent> events;
  testing::TempDir dir;
  std::unique_ptr<LogReader> reader;
  lcm::LCM lcm{"memq://"};
  common::ManualClock clock{1'800'000'000'000'000};
  Sink sink;
};

TEST_F(ReplayResignTest, WithoutResignTheRecordedBytesGoOutUnchanged) {
  ReplayOptions o;
  o.exclude = "HEALTH";
  Replayer r(lcm, clock, *reader, o);
  play(r);
  EXPECT_EQ(sink.got, recorded);
  EXPECT_EQ(r.resigned(), 0u);
}

TEST_F(ReplayResignTest, ResignedCommandsVerifyWithTheBenchKey) {
  const int64_t startup = clock.now_utime();
  clock.step_utime(5'000);  // the wall clock differs from the monotonic one: stamps follow the wall clock
  ReplayOptions o;
  o.exclude = "HEALTH";
  o.resign_key = bench_key;
  Replayer r(lcm, clock, *reader, o);
  const int64_t t0_utime = clock.now_utime();
  play(r);
  ASSERT_EQ(sink.got.size(), 3u);
  EXPECT_EQ(r.resigned(), 2u);
  const std::array<core::AuthKey, 1> bench{bench_key};
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(common::check_bytes(sink.got[i].data(), sink.got[i].size(), bench), core::TagCheck::kValid);
    const auto m = decode<ssm_command_t>(sink.got[i]);
    const auto old = decode<ssm_command_t>(recorded[i]);
    EXPECT_EQ(old.sender_seq, 41 + i);
    EXPECT_EQ(m.sender_seq, startup + 5'000 + 1 + i);  // the replay's start-up wall time in us, counting up
    EXPECT_GT(m.sender_seq, old.sender_seq);
    // The first event (received at t_log) is played at t0: its stamps move by t0 - t_log.
    EXPECT_EQ(m.utime, old.utime + (t0_utime - t_log));
    EXPECT_EQ(m.utime, t0_utime + 50'000 * i - 300);
    // Sent when played: the first at once, the second 50 ms later (steps of 10 ms).
    EXPECT_EQ(m.sent_utime, t0_utime + 50'000 * i);
    EXPECT_EQ(m.sender, "ssm_monitor");
  }
  EXPECT_EQ(sink.got[2], recorded[2]);  // ssm_status_t has no trailer: unchanged
}

}  // namespace
}  // namespace ssm::logger
