#include "ssm/logger/replayer.hpp"

#include <gtest/gtest.h>

#include "test_util.hpp"

namespace ssm::logger {
namespace {

struct Sink {
  std::vector<std::pair<std::string, std::vector<uint8_t>>> got;
  void on(const lcm::ReceiveBuffer* rb, const std::string& ch) {
    const auto* p = static_cast<const uint8_t*>(rb->data);
    got.emplace_back(ch, std::vector<uint8_t>(p, p + rb->data_size));
  }
};

class ReplayerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // Events every 100 ms alternating A and B; payload byte = index.
    std::vector<testing::RawEvent> ev;
    for (int i = 0; i < 10; ++i) ev.push_back({i % 2 ? "B" : "A", 5'000'000 + 100'000LL * i, {static_cast<uint8_t>(i)}});
    testing::write_log(dir / "r.lcm", ev);
    reader = std::make_unique<LogReader>(dir / "r.lcm");
    lcm.subscribe("[AB].*", &Sink::on, &sink);
  }
  void pump() {
    while (lcm.handleTimeout(0) > 0) {}
  }
  std::vector<int> payloads() const {
    std::vector<int> out;
    for (const auto& [ch, d] : sink.got) out.push_back(d.at(0));
    return out;
  }

  testing::TempDir dir;
  std::unique_ptr<LogReader> reader;
  lcm::LCM lcm{"memq://"};
  common::ManualClock clock{1'000'000};
  Sink sink;
};

TEST_F(ReplayerTest, PacesByTimestampsScaledBySpeed) {
  ReplayOptions o;
  o.speed = 2.0;
  o.exclude = "HEALTH";
  Replayer r(lcm, clock, *reader, o);
  EXPECT_EQ(r.selected(), 10u);
  auto next = r.step();  // first event at once
  pump();
  EXPECT_EQ(payloads(), std::vector<int>({0}));
  ASSERT_TRUE(next);
  EXPECT_EQ(*next, 1'000'000 + 50'000);  // 100 ms of log at 2x
  clock.advance_us(49'999);
  EXPECT_EQ(*r.step(), 1'050'000);  // not yet
  pump();
  EXPECT_EQ(sink.got.size(), 1u);
  clock.advance_us(1);
  r.step();
  pump();
  EXPECT_EQ(payloads(), std::vector<int>({0, 1}));
  clock.advance_us(200'000);  // 400 ms of log: events 2..5
  r.step();
  pump();
  EXPECT_EQ(payloads(), std::vector<int>({0, 1, 2, 3, 4, 5}));
  clock.advance_us(10'000'000);
  EXPECT_FALSE(r.step().has_value());  // all published: done
  pump();
  EXPECT_EQ(r.published(), 10u);
  EXPECT_EQ(sink.got.back().first, "B");
}

TEST_F(ReplayerTest, SeeksByTimeFiltersAndRemaps) {
  ReplayOptions o;
  o.speed = 0;  // as fast as possible
  o.start_s = 0.25;
  o.end_s = 0.7;  // events at 0.3 .. 0.7 s: 3..7
  o.exclude = "B";
  o.remap = {"A=A_OLD"};
  Replayer r(lcm, clock, *reader, o);
  EXPECT_EQ(r.selected(), 2u);  // 4 and 6
  EXPECT_FALSE(r.step().has_value());
  pump();
  ASSERT_EQ(sink.got.size(), 2u);
  EXPECT_EQ(sink.got[0].first, "A_OLD");
  EXPECT_EQ(payloads(), std::vector<int>({4, 6}));
}

TEST_F(ReplayerTest, LoopsOverTheRange) {
  ReplayOptions o;
  o.speed = 0;
  o.start_s = 0.8;
  o.loop = true;
  Replayer r(lcm, clock, *reader, o);
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(r.step().has_value());
  pump();
  EXPECT_EQ(payloads(), std::vector<int>({8, 9, 8, 9, 8, 9}));
  EXPECT_EQ(r.loops_done(), 2);
}

TEST_F(ReplayerTest, RejectsBadOptions) {
  ReplayOptions o;
  o.speed = -1;
  EXPECT_THROW(Replayer(lcm, clock, *reader, o), std::invalid_argument);
  o = {};
  o.start_s = 2;
  o.end_s = 1;
  EXPECT_THROW(Replayer(lcm, clock, *reader, o), std::invalid_argument);
  o = {};
  o.remap = {"A"};
  EXPECT_THROW(Replayer(lcm, clock, *reader, o), std::invalid_argument);
  o = {};
  o.channels = "(";
  EXPECT_THROW(Replayer(lcm, clock, *reader, o), std::invalid_argument);
}

}  // namespace
}  // namespace ssm::logger
