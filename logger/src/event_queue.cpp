#include "ssm/logger/event_queue.hpp"

#include <algorithm>

namespace ssm::logger {

EventQueue::EventQueue(std::size_t max_events, std::size_t max_bytes)
    : max_events_(std::max<std::size_t>(max_events, 1)), max_bytes_(max_bytes) {}

bool EventQueue::try_push(QueuedEvent&& ev) {
  {
    std::lock_guard lock(mu_);
    const std::size_t size = ev.data.size();
    // An event larger than the byte budget still goes into an empty queue,
    // so that one big message can never be refused forever.
    if (closed_ || q_.size() >= max_events_ || (!q_.empty() && bytes_ + size > max_bytes_)) {
      ++dropped_;
      return false;
    }
    bytes_ += size;
    q_.push_back(std::move(ev));
    high_water_ = std::max(high_water_, q_.size());
  }
  cv_.notify_one();
  return true;
}

bool EventQueue::pop_all(std::deque<QueuedEvent>& out, std::chrono::milliseconds timeout) {
  std::unique_lock lock(mu_);
  cv_.wait_for(lock, timeout, [&] { return closed_ || !q_.empty(); });
  const bool more = !(closed_ && q_.empty());
  while (!q_.empty()) {
    out.push_back(std::move(q_.front()));
    q_.pop_front();
  }
  bytes_ = 0;
  return more;
}

void EventQueue::close() {
  {
    std::lock_guard lock(mu_);
    closed_ = true;
  }
  cv_.notify_all();
}

std::size_t EventQueue::depth() const {
  std::lock_guard lock(mu_);
  return q_.size();
}
std::size_t EventQueue::bytes() const {
  std::lock_guard lock(mu_);
  return bytes_;
}
std::size_t EventQueue::high_water() const {
  std::lock_guard lock(mu_);
  return high_water_;
}
uint64_t EventQueue::dropped() const {
  std::lock_guard lock(mu_);
  return dropped_;
}

}  // namespace ssm::logger
