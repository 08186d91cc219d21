#pragma once
// Extends a device's wrapping clock to 64 bits. The range is the device's:
// CoLa-A/B "time since start-up" is a 32-bit microsecond counter (wraps after
// 2^32 us = 71.6 min); a Hokuyo SCIP timestamp is 24-bit milliseconds (wraps
// after 2^24 ms = 4.66 h). Raw values are given in microseconds in [0, range).
// A backward step of more than half the range is a wrap; a smaller one is a
// device restart, which starts over from the new value (and
// ClockOffsetEstimator resets on it).
#include <cstdint>

#include "ssm/core/base/time.hpp"

namespace ssm::core::inline base {

class DeviceClockUnwrapper {
 public:
  static constexpr std::int64_t kRange32Us = std::int64_t{1} << 32;
  static constexpr std::int64_t kRange24MsUs = (std::int64_t{1} << 24) * 1000;

  explicit DeviceClockUnwrapper(std::int64_t range_us = kRange32Us) : range_(range_us) {}

  TimeUs unwrap(std::int64_t raw_us) {
    if (initialized_) {
      if (raw_us < last_raw_ && last_raw_ - raw_us > range_ / 2) {
        epoch_ += range_;  // wrapped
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
  TimeUs later(TimeUs unwrapped_us, std::int64_t raw_us, std::int64_t raw_later_us) const {
    std::int64_t d = (raw_later_us - raw_us) % range_;
    if (d < 0) d += range_;
    return unwrapped_us + d;
  }
  // Starts over (a new connection); the range stays.
  void reset() { *this = DeviceClockUnwrapper{range_}; }
  std::int64_t range_us() const { return range_; }
  int restarts() const { return restarts_; }

 private:
  std::int64_t range_;
  bool initialized_ = false;
  std::int64_t last_raw_ = 0;
  std::int64_t epoch_ = 0;
  int restarts_ = 0;
};

}  // namespace ssm::core::base
