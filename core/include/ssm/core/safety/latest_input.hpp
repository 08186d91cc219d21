#pragma once
// The newest input of one kind that the monitor decides on (tracks, robot
// circles, occlusion map). An input older than the one held never replaces
// it: a delayed or re-ordered message must not make the data look fresher or
// different. One as new (the same utime) or newer does.
#include <optional>
#include <utility>

#include "ssm/core/base/time.hpp"

namespace ssm::core::inline safety {

template <class Input>  // a struct with `TimeUs utime`
class LatestInput {
 public:
  // Holds make() stamped `utime` when utime is not older than the held one's
  // and returns true; otherwise builds nothing and returns false (the caller
  // counts the refusal). `utime` is on the timeline the decision uses.
  template <class Make>
  bool offer(TimeUs utime, Make&& make) {
    if (held_ && utime < held_->utime) return false;
    held_ = std::forward<Make>(make)();
    held_->utime = utime;
    return true;
  }
  // Null before the first input.
  const Input* get() const { return held_ ? &*held_ : nullptr; }

 private:
  std::optional<Input> held_;
};

}  // namespace ssm::core::safety
