#pragma once
// ssm_replay's app: publishes a log's events on LCM paced by their
// timestamps. Seeking is by time through the reader's index (seconds from
// the log's first event), never by byte position. Pacing runs on the
// monotonic clock (a wall-clock step never bunches or stalls the replay);
// the wall clock only stamps re-signed messages (--resign, resign.hpp).
// Without --resign the recorded bytes go out unchanged: old tags, old
// sender_seqs, old utimes, which a live cell rejects.
#include <lcm/lcm-cpp.hpp>

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "ssm/common/clock.hpp"
#include "ssm/common/health.hpp"
#include "ssm/logger/channel_filter.hpp"
#include "ssm/logger/log_reader.hpp"
#include "ssm/logger/log_select.hpp"
#include "ssm/logger/resign.hpp"

namespace ssm::logger {

struct ReplayOptions {
  double speed = 1.0;      // 2 = twice as fast; 0 = as fast as possible
  double start_s = 0.0;    // from the log's first event
  double end_s = std::numeric_limits<double>::infinity();
  std::string channels, exclude;
  std::vector<std::string> remap;  // "FROM=TO"
  bool loop = false;
  double health_rate_hz = 2.0;
  // Re-sign every message of a signed type with this key (bench work).
  std::optional<core::AuthKey> resign_key;
};

class Replayer {
 public:
  // Throws std::invalid_argument for bad options (negative speed, end < start,
  // bad regex or remap).
  Replayer(lcm::LCM& lcm, const common::Clock& clock, const LogReader& reader, ReplayOptions options);

  // Publishes every event due by now; returns when the next one is due (on
  // the monotonic clock, Clock::now_mono), or nothing when the replay has finished. With speed 0 it publishes a batch
  // per call so the caller still gets to check signals.
  std::optional<core::TimeUs> step();
  void publish_health();  // when due

  std::size_t selected() const { return selected_.size(); }
  uint64_t published() const { return published_; }
  uint64_t publish_errors() const { return publish_errors_; }
  int loops_done() const { return loops_; }
  uint64_t resigned() const { return resigned_; }
  uint64_t resign_errors() const { return resign_errors_; }

 private:
  core::TimeUs due_us(std::size_t k) const;

  lcm::LCM& lcm_;
  const common::Clock& clock_;
  const LogReader& reader_;
  ReplayOptions opts_;
  ChannelRemap remap_;
  std::vector<std::size_t> selected_;
  std::vector<std::string> out_channel_;  // remapped name per reader channel id
  common::HealthReporter health_;
  std::size_t next_ = 0;
  bool started_ = false;
  core::TimeUs t0_mono_ = 0;   // monotonic time the first selected event of this pass went out
  core::TimeUs t0_utime_ = 0;  // the same moment on the wall clock (stamps of re-signed messages)
  core::TimeUs base_utime_ = 0;  // its log time
  std::optional<Resigner> resigner_;
  uint64_t resigned_ = 0, resign_errors_ = 0, resigned_reported_ = 0, resign_errors_reported_ = 0;
  uint64_t published_ = 0, publish_errors_ = 0, published_reported_ = 0, errors_reported_ = 0;
  uint64_t published_bytes_ = 0, bytes_reported_ = 0;
  int64_t lag_us_ = 0;  // how late the last event went out against its schedule
  int loops_ = 0;
};

}  // namespace ssm::logger
