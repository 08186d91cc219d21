#pragma once
// Extends a device's 32-bit microsecond counter (CoLa-A "time since start-up",
// which wraps after 2^32 us = 71.6 min) to 64 bits. A backward step of more
// than half the range is a wrap; a smaller one is a device restart, which
// starts over from the new value (and ClockOffsetEstimator resets on it).
#include <cstdint>

#include "ssm/core/base/time.hpp"

namespace ssm::core::inline base {

class DeviceClockUnwrapper {
 public:
  static constexpr std::int64_t kRange = std::int64_t{1} << 32;

  TimeUs unwrap(std::uint32_t raw_us) {
    if (initialized_) {
      if (raw_us < last_raw_ && last_raw_ - raw_us > kRange / 2) {
        epoch_ += kRange;  // wrapped
      } else if (raw_us < last_raw_) {
        epoch_ = 0;  // restarted
        ++restarts_;
      }
    }
    initialized_ = true;
    last_raw_ = raw_us;
    return epoch_ + raw_us;
  }
  // A later time of the same scan (e.g. time of transmission), modulo the wrap.
  static TimeUs later(TimeUs unwrapped_us, std::uint32_t raw_us, std::uint32_t raw_later_us) {
    return unwrapped_us + static_cast<std::int64_t>(static_cast<std::uint32_t>(raw_later_us - raw_us));
  }
  void reset() { *this = DeviceClockUnwrapper{}; }
  int restarts() const { return restarts_; }

 private:
  bool initialized_ = false;
  std::uint32_t last_raw_ = 0;
  std::int64_t epoch_ = 0;
  int restarts_ = 0;
};

}  // namespace ssm::core::base
