#pragma once
// At most one log line per key per period. Bad input is counted every time
// (in HEALTH) but logged rarely: a flood of rogue or malformed messages must
// not flood the log or slow the loop. Pure: time is an argument (monotonic).
#include <cstddef>
#include <map>
#include <string>
#include <string_view>

#include "ssm/core/base/time.hpp"

namespace ssm::core::inline base {

class LogRateLimit {
 public:
  // max_keys bounds the memory an attacker can make us spend on distinct keys
  // (claimed sender names, say): past it the table starts afresh.
  explicit LogRateLimit(DurationUs period_us = 1'000'000, std::size_t max_keys = 256)
      : period_us_(period_us), max_keys_(max_keys) {}

  // True when a line for `key` may be logged at now_mono_us (and counts it as
  // logged); false while the key's last line is younger than the period.
  bool allow(std::string_view key, TimeUs now_mono_us) {
    auto it = last_us_.find(key);
    if (it == last_us_.end()) {
      if (last_us_.size() >= max_keys_) last_us_.clear();
      last_us_.emplace(std::string(key), now_mono_us);
      return true;
    }
    if (now_mono_us - it->second < period_us_) return false;
    it->second = now_mono_us;
    return true;
  }
  // The single-key form, for a limiter that guards one message.
  bool allow(TimeUs now_mono_us) { return allow({}, now_mono_us); }

 private:
  DurationUs period_us_;
  std::size_t max_keys_;
  std::map<std::string, TimeUs, std::less<>> last_us_;
};

}  // namespace ssm::core::base
