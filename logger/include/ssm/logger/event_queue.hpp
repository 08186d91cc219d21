#pragma once
// The bounded queue between the LCM receive handler and the writer thread.
// A full queue drops the new event and counts it: the receive path must never
// block (a blocked handler backs up LCM and loses messages unseen).
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <vector>

namespace ssm::logger {

struct QueuedEvent {
  std::string channel;
  int64_t utime = 0;
  std::vector<uint8_t> data;
};

class EventQueue {
 public:
  // Bounded both in events and in payload bytes.
  EventQueue(std::size_t max_events, std::size_t max_bytes);

  // False (and counted in dropped()) when full or closed.
  bool try_push(QueuedEvent&& ev);
  // Waits up to `timeout` for events, then moves every queued event to the
  // back of `out`. Returns false once closed and empty.
  bool pop_all(std::deque<QueuedEvent>& out, std::chrono::milliseconds timeout);
  void close();  // wakes the consumer; later pushes are dropped

  std::size_t depth() const;
  std::size_t bytes() const;
  std::size_t high_water() const;  // deepest the queue has been
  uint64_t dropped() const;

 private:
  const std::size_t max_events_, max_bytes_;
  mutable std::mutex mu_;
  std::condition_variable cv_;
  std::deque<QueuedEvent> q_;
  std::size_t bytes_ = 0, high_water_ = 0;
  uint64_t dropped_ = 0;
  bool closed_ = false;
};

}  // namespace ssm::logger
