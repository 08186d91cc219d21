#pragma once
// The one place processes read time (docs/time.md). Two clocks:
// - now_utime(): microseconds since the Unix epoch (the wall clock), for the
//   `utime` stamps of messages and for comparing with other hosts' stamps;
// - now_mono(): microseconds of a monotonic clock (CLOCK_MONOTONIC, arbitrary
//   origin), for every interval: watchdogs, heartbeats, timeouts, backoff,
//   hold times, rate limits. A wall-clock step (NTP) never moves it.
// Apps take a Clock& so that tests can drive them with ManualClock; core/
// never sees a clock, only TimeUs values.
#include <atomic>
#include <chrono>

#include "ssm/core/base/time.hpp"

namespace ssm::common {

class Clock {
 public:
  virtual ~Clock() = default;
  virtual core::TimeUs now_utime() const = 0;
  virtual core::TimeUs now_mono() const = 0;
};

class SystemClock final : public Clock {
 public:
  core::TimeUs now_utime() const override {
    using namespace std::chrono;
    return duration_cast<microseconds>(system_clock::now().time_since_epoch()).count();
  }
  core::TimeUs now_mono() const override {
    using namespace std::chrono;
    return duration_cast<microseconds>(steady_clock::now().time_since_epoch()).count();
  }
};

// Both clocks start at `start_us` and advance together; step_utime() moves
// only the wall clock (an NTP step), as on a real host.
class ManualClock final : public Clock {
 public:
  explicit ManualClock(core::TimeUs start_us = 1'700'000'000'000'000) : utime_(start_us), mono_(start_us) {}
  core::TimeUs now_utime() const override { return utime_.load(); }
  core::TimeUs now_mono() const override { return mono_.load(); }
  // Sets both clocks to `t` (tests that think in one timeline).
  void set_us(core::TimeUs t) {
    utime_.store(t);
    mono_.store(t);
  }
  void advance_us(core::DurationUs d) {
    utime_.fetch_add(d);
    mono_.fetch_add(d);
  }
  void step_utime(core::DurationUs d) { utime_.fetch_add(d); }

 private:
  std::atomic<core::TimeUs> utime_;
  std::atomic<core::TimeUs> mono_;
};

}  // namespace ssm::common
