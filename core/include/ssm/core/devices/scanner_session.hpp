#pragma once
// The scanner driver's side of one scanner link, without I/O, for any
// protocol (core::ScannerLink: CoLa-A, CoLa-B, SCIP 2.0). The
// process tells it what happened - a connection opened or broke, bytes
// arrived, time passed - and carries out what it answers: connect, send,
// close, publish a scan, log. Everything the link decides is here: when to
// connect and reconnect, what to send once connected, what the bytes are
// (whole decoded scans stamped on the host clock; malformed telegrams and
// device errors counted and reported), when a silent stream counts as lost.
// Pure: time is an argument, monotonic (`*_mono_us`) for every interval,
// epoch (`*_utime`) for the stamps.
//
// Reconnect (core::Backoff): a failed attempt backs off exponentially (initial
// delay, doubled, up to the ceiling); a lost connection is retried after the
// initial delay (a restarted device is back quickly); scans flowing reset the
// backoff. A new connection starts the byte stream, the device-clock
// unwrapper and the clock offset estimate over: the device may have
// restarted, and its clock with it.
//
// Stamps: the 32-bit device times are unwrapped; the offset is estimated from
// (transmission time, arrival on the monotonic clock), the time closest to the
// arrival, and applied to the measurement time; then wall minus monotonic at
// the arrival is added, so a wall-clock step moves the stamps at once while
// the drift-tracking estimate is never disturbed by it (docs/time.md).
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "ssm/core/base/backoff.hpp"
#include "ssm/core/base/clock_offset.hpp"
#include "ssm/core/base/device_clock.hpp"
#include "ssm/core/base/time.hpp"
#include "ssm/core/devices/scanner_link.hpp"

namespace ssm::core::inline devices {

struct ScannerSessionConfig {
  std::string endpoint;                      // "host:port", named in the reasons the session gives
  ScanProtocol protocol = ScanProtocol::kColaA;
  DurationUs backoff_initial_us = 100'000;
  DurationUs backoff_max_us = 2'000'000;
  DurationUs stream_timeout_us = 1'000'000;  // connected and no bytes this long: lost
  double max_drift_ppm = 100.0;              // the clock offset estimate may rise this fast
};

// A whole, decoded scan with its stamps.
struct StampedScan {
  DeviceScan scan;
  TimeUs host_utime = 0;  // measurement time on the host's epoch clock
  TimeUs device_us = 0;   // the same instant on the device clock, unwrapped
  double gap_s = 0.0;     // > 0: it ended a gap (arrived more than 2.5 periods after the previous scan)
};

struct ScannerSessionCounters {
  std::uint64_t scans = 0;
  std::uint64_t connect_failures = 0;
  std::uint64_t disconnects = 0;
  std::uint64_t reconnects = 0;  // connections after the first
  std::uint64_t seq_gaps = 0;    // the scan counter did not advance by 1
  std::uint64_t scan_gaps = 0;   // arrivals more than 2.5 periods apart
  double last_gap_s = 0.0, max_gap_s = 0.0;
};

class ScannerSession {
 public:
  enum class State : std::uint8_t { kWaiting, kConnecting, kStreaming };

  // ---- what the caller must do, in order
  struct Connect {};   // start connecting; answer on_connected or on_disconnected
  struct Send {        // write `bytes`; on failure answer on_disconnected
    std::string bytes;
  };
  struct Disconnect {  // close the connection (the session is already waiting)
    std::string reason;
  };
  struct PublishScan {  // a whole, decoded scan with its stamps
    StampedScan scan;
  };
  enum class LogLevel : std::uint8_t { kDebug, kInfo, kWarn };
  struct Log {
    LogLevel level = LogLevel::kInfo;
    std::string key;  // rate-limit key (bad input: one line per key a second); empty: always
    std::string text;
  };
  using Action = std::variant<Connect, Send, Disconnect, PublishScan, Log>;
  using Actions = std::vector<Action>;

  // Waiting from now_mono_us, the first attempt due at once.
  ScannerSession(ScannerSessionConfig config, TimeUs now_mono_us);

  // ---- inputs
  // Timers: Connect when waiting and the attempt is due; Disconnect when
  // streaming but silent for stream_timeout. Call it after the other inputs
  // of a loop turn (a stream is silent only if this turn's reads were empty).
  Actions tick(TimeUs now_mono_us);
  // The connection (asked for by Connect) is open: Send the request for scans.
  Actions on_connected(TimeUs now_mono_us);
  // The attempt failed (backed off) or the open connection broke (retried
  // after the initial delay). `reason`: the connection's error.
  Actions on_disconnected(const std::string& reason, TimeUs now_mono_us);
  // Bytes read from the connection, arrived at now on both clocks.
  Actions on_bytes(std::string_view bytes, TimeUs arrival_mono_us, TimeUs arrival_utime);
  // Sent before closing at shutdown: stop the stream.
  std::string stop_request() const;

  // ---- state (HEALTH, tests)
  State state() const { return state_; }
  bool streaming() const { return state_ == State::kStreaming; }
  TimeUs next_attempt_mono_us() const { return next_attempt_mono_us_; }
  TimeUs disconnected_since_mono_us() const { return disconnected_since_mono_us_; }
  // Why the last attempt failed or the connection was lost; empty while streaming.
  const std::string& last_error() const { return last_error_; }
  // Seconds since the last scan arrived; -1 before the first.
  double scan_age_s(TimeUs now_mono_us) const;
  // From the telegrams' scan frequency (0.04 s until one says).
  double period_s() const { return period_s_; }
  const ScannerSessionCounters& counters() const { return c_; }
  LinkCounters stream_counters() const { return link_->counters(); }
  // Host epoch minus device clock, as of the last scan.
  DurationUs clock_offset_us() const { return offset_.offset_us() + epoch_minus_mono_us_; }
  // The device clock onto the monotonic clock.
  const ClockOffsetEstimator& clock_offset() const { return offset_; }
  // Estimator and unwrapper restarts.
  int clock_resets() const { return offset_.resets() + unwrap_.restarts(); }
  const ScannerSessionConfig& config() const { return cfg_; }

 private:
  StampedScan stamp(DeviceScan scan, TimeUs arrival_mono_us, TimeUs arrival_utime);
  void lost(const std::string& reason, TimeUs now_mono_us, Actions& out);

  ScannerSessionConfig cfg_;
  State state_ = State::kWaiting;
  Backoff backoff_;
  std::unique_ptr<ScannerLink> link_;
  ClockOffsetEstimator offset_;
  DeviceClockUnwrapper unwrap_;
  DurationUs epoch_minus_mono_us_ = 0;  // wall minus monotonic clock at the last scan
  TimeUs next_attempt_mono_us_ = 0;
  TimeUs disconnected_since_mono_us_ = 0;
  TimeUs last_bytes_mono_us_ = 0;
  TimeUs last_scan_mono_us_ = 0;
  bool have_scan_ = false;
  bool ever_connected_ = false;
  bool have_seq_ = false;
  std::uint32_t last_seq_ = 0;
  double period_s_ = 0.04;
  std::string last_error_;
  ScannerSessionCounters c_;
};

}  // namespace ssm::core::devices
