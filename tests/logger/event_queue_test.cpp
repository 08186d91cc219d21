#include "ssm/logger/event_queue.hpp"

#include <gtest/gtest.h>

#include <thread>

namespace ssm::logger {
namespace {

QueuedEvent ev(std::size_t bytes, int64_t t = 0) { return {"CH", t, std::vector<uint8_t>(bytes, 1)}; }

TEST(EventQueue, DropsAndCountsWhenFullOfEvents) {
  EventQueue q(3, 1 << 20);
  EXPECT_TRUE(q.try_push(ev(10, 1)));
  EXPECT_TRUE(q.try_push(ev(10, 2)));
  EXPECT_TRUE(q.try_push(ev(10, 3)));
  EXPECT_FALSE(q.try_push(ev(10, 4)));
  EXPECT_FALSE(q.try_push(ev(10, 5)));
  EXPECT_EQ(q.dropped(), 2u);
  EXPECT_EQ(q.depth(), 3u);
  EXPECT_EQ(q.bytes(), 30u);
  std::deque<QueuedEvent> out;
  EXPECT_TRUE(q.pop_all(out, std::chrono::milliseconds(0)));
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0].utime, 1);  // first in, first out; the newest were dropped
  EXPECT_EQ(out[2].utime, 3);
  EXPECT_EQ(q.depth(), 0u);
  EXPECT_EQ(q.high_water(), 3u);
  EXPECT_TRUE(q.try_push(ev(10, 6)));  // room again
}

TEST(EventQueue, DropsWhenFullOfBytesButAlwaysTakesOneEvent) {
  EventQueue q(100, 25);
  EXPECT_TRUE(q.try_push(ev(20)));
  EXPECT_FALSE(q.try_push(ev(10)));  // 30 > 25
  EXPECT_TRUE(q.try_push(ev(5)));
  std::deque<QueuedEvent> out;
  q.pop_all(out, std::chrono::milliseconds(0));
  EXPECT_TRUE(q.try_push(ev(1000)));  // larger than the budget, but the queue is empty
  EXPECT_EQ(q.dropped(), 1u);
}

TEST(EventQueue, CloseWakesTheConsumerAndDrains) {
  EventQueue q(10, 1000);
  q.try_push(ev(1));
  std::deque<QueuedEvent> out;
  std::thread closer([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    q.close();
  });
  EXPECT_TRUE(q.pop_all(out, std::chrono::seconds(10)));  // the queued event
  out.clear();
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_FALSE(q.pop_all(out, std::chrono::seconds(10)));  // closed and empty: returns at close
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(5));
  closer.join();
  EXPECT_FALSE(q.try_push(ev(1)));
}

}  // namespace
}  // namespace ssm::logger
