#pragma once
// Exponential reconnect backoff: initial delay, doubled after every failure up
// to a ceiling, back to the initial delay after a success. Pure (time is an
// argument), so the reconnect schedule is unit-testable.
#include <algorithm>

#include "ssm/core/base/time.hpp"

namespace ssm::core::inline base {

class Backoff {
 public:
  Backoff(DurationUs initial_us, DurationUs max_us) : initial_us_(initial_us), max_us_(std::max(initial_us, max_us)) {}

  // A failed attempt at now_us: returns when the next attempt is due.
  TimeUs failed(TimeUs now_us) {
    const DurationUs delay = current_us();
    ++failures_;
    return now_us + delay;
  }
  void succeeded() { failures_ = 0; }
  // The delay the next failure will impose.
  DurationUs current_us() const {
    DurationUs d = initial_us_;
    for (int i = 0; i < failures_ && d < max_us_; ++i) d *= 2;
    return std::min(d, max_us_);
  }
  int failures() const { return failures_; }

 private:
  DurationUs initial_us_, max_us_;
  int failures_ = 0;
};

}  // namespace ssm::core::base
