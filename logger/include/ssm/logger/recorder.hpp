#pragma once
// ssm_logger's app: LCM handler -> bounded queue -> writer thread -> log file.
// The handler only filters and enqueues; the writer thread owns the file,
// flushes it periodically and once more when stopped.
#include <lcm/lcm-cpp.hpp>

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>

#include "ssm/common/clock.hpp"
#include "ssm/common/health.hpp"
#include "ssm/logger/channel_filter.hpp"
#include "ssm/logger/event_queue.hpp"
#include "ssm/logger/log_writer.hpp"

namespace ssm::logger {

struct RecorderOptions {
  std::filesystem::path output;
  std::string channels;                   // include regex, empty = all
  std::string exclude;                    // exclude regex, empty = none
  uint64_t split_bytes = 0;               // 0 = one file
  std::size_t queue_events = 20000;
  std::size_t queue_bytes = 512u << 20;
  int flush_ms = 250;
  double health_rate_hz = 2.0;
};

struct RecorderStats {
  uint64_t received = 0;   // accepted by the channel filter
  uint64_t filtered = 0;   // seen but not selected
  uint64_t written = 0;
  uint64_t dropped = 0;    // queue full
  uint64_t write_errors = 0;
  uint64_t bytes_written = 0;
  uint64_t decode_errors = 0;  // payload too short to hold an LCM fingerprint (still recorded)
  uint64_t unknown_type = 0;   // fingerprint of no lcmtypes/ type (still recorded)
  std::size_t queue_depth = 0, queue_high_water = 0;
  int parts = 0;
  bool rotation_failed = false;  // --split-mb stopped: a next part could not be created
};

class Recorder {
 public:
  // Opens the output (throws WriteError when it exists) and subscribes.
  Recorder(lcm::LCM& lcm, const common::Clock& clock, RecorderOptions options);
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  // Main thread, between handleTimeout calls: publishes HEALTH when due.
  void poll();
  // Unsubscribes, writes what is queued, flushes and closes. Idempotent.
  void stop();

  RecorderStats stats() const;
  std::filesystem::path current_file() const;

 private:
  void on_message(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
  void writer_loop();

  lcm::LCM& lcm_;
  const common::Clock& clock_;
  RecorderOptions opts_;
  ChannelFilter filter_;
  EventQueue queue_;
  std::unique_ptr<LogWriter> writer_;
  common::HealthReporter health_;
  lcm::Subscription* sub_ = nullptr;
  std::thread thread_;
  bool stopped_ = false;

  std::atomic<uint64_t> received_{0}, filtered_{0}, written_{0}, write_errors_{0}, bytes_written_{0};
  std::atomic<uint64_t> decode_errors_{0}, unknown_type_{0};
  std::atomic<int> parts_{1};
  std::atomic<bool> rotation_failed_{false};
  RecorderStats reported_;  // what HEALTH has counted so far (main thread)
  uint64_t bytes_at_publish_ = 0;  // for write_mb_s, over the last HEALTH interval
  core::TimeUs last_publish_mono_ = 0;  // monotonic time of the last HEALTH
  bool has_published_ = false;
};

}  // namespace ssm::logger
