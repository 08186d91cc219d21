#pragma once
// How far one sender's clock may be ahead of ours (docs/time.md).
//
// Every safety message carries `sent_utime`, the sender's clock when it
// published. For each received message, receive_utime - sent_utime is the
// transit time minus the sender's clock offset (sender ahead: offset > 0), so
// the smallest difference over recent messages is the offset plus the
// smallest transit seen, and -min is the offset up to that transit (about
// 0.1 ms on one LCM hop): `ahead_us()`. An input's age is its raw age
// (our now - its utime) plus ahead_us(): right for a sender behind us too.
// A sender ahead by more than the configured bound is a fault of its own.
//
// The minimum is over a sliding window of monotonic time, so a clock that is
// stepped (NTP) is followed within the window. Pure: times are arguments.
#include <deque>
#include <optional>

#include "ssm/core/base/time.hpp"

namespace ssm::core::inline base {

class ClockSkewEstimator {
 public:
  explicit ClockSkewEstimator(DurationUs window_us) : window_us_(window_us) {}

  // One accepted message: our epoch clock at receipt, its sent_utime, our monotonic clock.
  void add(TimeUs receive_utime, TimeUs sent_utime, TimeUs now_mono);

  // Estimated offset of the sender's clock ahead of ours, us (negative: behind);
  // nothing before the first message or when the window has emptied.
  std::optional<DurationUs> ahead_us(TimeUs now_mono) const;

  // utime of the sender expressed on our epoch clock.
  TimeUs to_local(TimeUs sender_utime, TimeUs now_mono) const {
    return sender_utime - ahead_us(now_mono).value_or(0);
  }

 private:
  struct Sample {
    TimeUs mono;
    DurationUs diff;  // receive - sent
  };
  DurationUs window_us_;
  // Monotonic deque: mono increasing, diff increasing; front is the window's minimum.
  mutable std::deque<Sample> samples_;
  void expire(TimeUs now_mono) const;
};

}  // namespace ssm::core::base
