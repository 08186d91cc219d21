#pragma once
// The one place processes read time. Apps take a Clock& so that tests can
// drive them with ManualClock; core/ never sees a clock, only TimeUs values.
#include <atomic>
#include <chrono>

#include "ssm/core/time.hpp"

namespace ssm::common {

class Clock {
 public:
  virtual ~Clock() = default;
  virtual core::TimeUs now_us() const = 0;
};

class SystemClock final : public Clock {
 public:
  core::TimeUs now_us() const override {
    using namespace std::chrono;
    return duration_cast<microseconds>(system_clock::now().time_since_epoch()).count();
  }
};

class ManualClock final : public Clock {
 public:
  explicit ManualClock(core::TimeUs start_us = 1'700'000'000'000'000) : now_(start_us) {}
  core::TimeUs now_us() const override { return now_.load(); }
  void set_us(core::TimeUs t) { now_.store(t); }
  void advance_us(core::DurationUs d) { now_.fetch_add(d); }

 private:
  std::atomic<core::TimeUs> now_;
};

}  // namespace ssm::common
