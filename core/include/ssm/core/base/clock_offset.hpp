#pragma once
// Maps a device clock (scanner, robot controller) onto the host clock.
//
// Each message gives a pair (device time, host arrival time); their difference
// is the clock offset plus a transport delay that is never negative. The
// smallest difference seen is therefore the best offset estimate (it tracks the
// delay floor), and unlike the arrival time alone it does not jitter with
// scheduling and network queueing. Clocks drift, so the estimate may rise by at
// most `max_drift_ppm` of elapsed device time; a lower observation is taken at
// once. A device clock that jumps (reset, wrap) restarts the estimate.
#include <cmath>
#include <cstdint>

#include "ssm/core/base/time.hpp"

namespace ssm::core::inline base {

class ClockOffsetEstimator {
 public:
  explicit ClockOffsetEstimator(double max_drift_ppm = 100.0, DurationUs jump_threshold_us = 1'000'000)
      : max_drift_(max_drift_ppm * 1e-6), jump_threshold_us_(jump_threshold_us) {}

  // Feeds one observation; returns the device time mapped to host time.
  TimeUs update(TimeUs device_us, TimeUs host_arrival_us) {
    const DurationUs observed = host_arrival_us - device_us;
    if (!initialized_ || device_us < last_device_us_ || observed - offset_us_ > jump_threshold_us_) {
      if (initialized_) ++resets_;
      offset_us_ = observed;
      initialized_ = true;
    } else {
      const auto allowance = static_cast<DurationUs>(std::llround(max_drift_ * static_cast<double>(device_us - last_device_us_)));
      offset_us_ = observed < offset_us_ + allowance ? observed : offset_us_ + allowance;
    }
    last_device_us_ = device_us;
    return device_us + offset_us_;
  }

  TimeUs to_host(TimeUs device_us) const { return device_us + offset_us_; }
  DurationUs offset_us() const { return offset_us_; }
  bool initialized() const { return initialized_; }
  int resets() const { return resets_; }

 private:
  double max_drift_;
  DurationUs jump_threshold_us_;
  bool initialized_ = false;
  DurationUs offset_us_ = 0;
  TimeUs last_device_us_ = 0;
  int resets_ = 0;
};

}  // namespace ssm::core::base
