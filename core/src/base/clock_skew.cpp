#include "ssm/core/base/clock_skew.hpp"

namespace ssm::core::inline base {

void ClockSkewEstimator::expire(TimeUs now_mono) const {
  while (!samples_.empty() && now_mono - samples_.front().mono > window_us_) samples_.pop_front();
}

void ClockSkewEstimator::add(TimeUs receive_utime, TimeUs sent_utime, TimeUs now_mono) {
  const DurationUs diff = receive_utime - sent_utime;
  // A newer sample with a smaller difference makes every older larger one
  // irrelevant for the rest of their lifetime in the window.
  while (!samples_.empty() && samples_.back().diff >= diff) samples_.pop_back();
  samples_.push_back({now_mono, diff});
  expire(now_mono);
}

std::optional<DurationUs> ClockSkewEstimator::ahead_us(TimeUs now_mono) const {
  expire(now_mono);
  if (samples_.empty()) return std::nullopt;
  return -samples_.front().diff;
}

}  // namespace ssm::core::base
