#pragma once
// scanner_driver's app: keeps a CoLa-A stream from one scanner alive and
// publishes every whole, valid scan as laser_scan_t (SPEC section 4).
//
// Loop turn: connect when due (exponential backoff after failures), read what
// arrived, feed it to core::cola::ScanStream, stamp each scan on the host
// clock through ClockOffsetEstimator, sign and publish it, and keep HEALTH
// current. A stream that goes silent for stream_timeout_s is treated as lost.
//
// Clocks (docs/time.md): scan utimes are epoch (the device clock mapped onto
// the host's wall clock); every interval (backoff, stream timeout, scan age
// and gaps, HEALTH period) is measured on the monotonic clock.
#include <lcm/lcm-cpp.hpp>

#include <string>

#include "ssm/common/clock.hpp"
#include "ssm/common/health.hpp"
#include "ssm/common/signed_channel.hpp"
#include "ssm/core/base/backoff.hpp"
#include "ssm/core/base/clock_offset.hpp"
#include "ssm/core/devices/cola_stream.hpp"
#include "ssm/core/base/device_clock.hpp"
#include "tcp_client.hpp"

namespace ssm::scanner_driver {

struct DriverOptions {
  std::string id;           // scanner id as in the cell config
  std::string host;
  int port = 0;
  std::string channel;      // empty: SCAN_<id>
  std::string sender;       // empty: scanner_<id> (the name consumers accept on the channel)
  core::AuthKey key{};      // signs every scan (loaded from --key-file by main)
  // Not on the command line (SPEC fixes it); documented in README.md.
  double health_rate_hz = 5.0;
  int connect_timeout_ms = 500;
  double backoff_initial_s = 0.1;
  double backoff_max_s = 2.0;
  double stream_timeout_s = 1.0;  // connected but no bytes this long: reconnect
  int poll_ms = 50;               // longest wait per loop turn
  double max_drift_ppm = 100.0;   // clock offset estimate may rise this fast

  std::string scan_channel() const { return channel.empty() ? "SCAN_" + id : channel; }
  std::string sender_name() const { return sender.empty() ? "scanner_" + id : sender; }
};

class DriverApp {
 public:
  DriverApp(lcm::LCM& lcm, const common::Clock& clock, DriverOptions options);

  // One loop turn: waits at most poll_ms.
  void run_once();
  // Sends "sEN LMDscandata 0" when connected (polite stop); then closes.
  void stop();

  bool connected() const { return client_.open(); }
  std::uint64_t scans_published() const { return published_; }
  std::uint64_t malformed() const { return stream_.counters().malformed; }
  std::uint64_t reconnects() const { return reconnects_; }
  const core::ClockOffsetEstimator& clock_offset() const { return offset_; }
  const common::MessageSigner& signer() const { return signer_; }

 private:
  // *_mono: monotonic clock (intervals); *_utime: epoch (stamps).
  void try_connect(core::TimeUs now_mono);
  void lose_connection(core::TimeUs now_mono, const std::string& why);
  void handle_bytes(const std::string& bytes, core::TimeUs arrival_utime, core::TimeUs arrival_mono);
  void publish_scan(const core::cola::DecodedScan& scan, core::TimeUs arrival_utime, core::TimeUs arrival_mono);
  void update_health(core::TimeUs now_mono);

  lcm::LCM& lcm_;
  const common::Clock& clock_;
  DriverOptions opt_;
  std::string scan_channel_;
  TcpClient client_;
  core::cola::ScanStream stream_;
  core::ClockOffsetEstimator offset_;
  core::DurationUs epoch_minus_mono_us_ = 0;  // wall minus monotonic clock at the last scan
  core::DeviceClockUnwrapper unwrap_;
  core::Backoff backoff_;
  common::HealthReporter health_;
  common::MessageSigner signer_;

  core::TimeUs next_attempt_mono_ = 0;
  core::TimeUs last_bytes_mono_ = 0;    // bytes last arrived
  core::TimeUs last_scan_mono_ = 0;     // arrival of the last published scan (when have_scan_)
  bool have_scan_ = false;
  core::TimeUs disconnected_since_mono_ = 0;
  std::string last_error_;
  bool ever_connected_ = false;
  bool have_seq_ = false;
  std::uint32_t last_seq_ = 0;
  double period_s_ = 0.04;            // from the telegrams' scan frequency
  std::uint64_t published_ = 0, reconnects_ = 0;
  std::uint64_t malformed_reported_ = 0, malformed_at_last_publish_ = 0;
  double last_gap_s_ = 0.0, max_gap_s_ = 0.0;
};

}  // namespace ssm::scanner_driver
