#pragma once
// scanner_driver's app: keeps a CoLa-A stream from one scanner alive and
// publishes every whole, valid scan as laser_scan_t (scanner_driver/README.md).
//
// What the link decides is core::ScannerSession's (when to connect and
// reconnect, what to send, what the bytes are, how scans are stamped, when a
// silent stream is lost); this app carries out its actions. Loop turn: poll
// the connection (common::TcpConnection, non-blocking) for at most poll_ms,
// hand the session what happened (connected, bytes, closed), tick it; sign
// and publish the scans it returns, log what it says to (bad input at most
// once a second per kind, core::LogRateLimit) and keep HEALTH current.
//
// Clocks (docs/time.md): scan utimes are epoch (the device clock mapped onto
// the host's wall clock); every interval (backoff, stream timeout, scan age
// and gaps, HEALTH period) is measured on the monotonic clock.
#include <lcm/lcm-cpp.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "ssm/common/clock.hpp"
#include "ssm/common/health.hpp"
#include "ssm/common/signed_channel.hpp"
#include "ssm/common/tcp.hpp"
#include "ssm/core/base/log_rate_limit.hpp"
#include "ssm/core/cell/device_profile.hpp"
#include "ssm/core/devices/scanner_session.hpp"

namespace ssm::scanner_driver {

struct DriverOptions {
  std::string id;           // scanner id as in the cell config
  std::string host;
  int port = 0;
  core::ScanProtocol protocol = core::ScanProtocol::kColaA;
  std::string channel;      // empty: SCAN_<id>
  std::string sender;       // empty: scanner_<id> (the name consumers accept on the channel)
  core::AuthKey key{};      // signs every scan (loaded from --key-file by main)
  // From --device's profile: the scans' range limits instead of the
  // protocol's defaults (the telegrams do not carry them).
  std::optional<double> range_min_m;
  std::optional<double> range_max_m;
  // Fixed by design, not on the command line; documented in README.md.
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

// --device: a profile name, looked up as NAME.yaml in `dirs` in order, or a
// path ending in .yaml. Throws std::runtime_error saying where it looked and
// which profiles it knows; config::ConfigError for a broken profile.
core::DeviceProfile find_device(const std::string& value, const std::vector<std::filesystem::path>& dirs);

// Where --device looks without --devices-dir: config/devices in the working
// directory, then ../../config/devices from the executable's directory (the
// source tree, for a binary in build-*/bin/).
std::vector<std::filesystem::path> default_device_dirs(const std::filesystem::path& executable);

class DriverApp {
 public:
  DriverApp(lcm::LCM& lcm, const common::Clock& clock, DriverOptions options);

  // One loop turn: waits at most poll_ms.
  void run_once();
  // Sends "sEN LMDscandata 0" when connected (polite stop); then closes.
  void stop();

  bool connected() const { return session_.streaming(); }
  std::uint64_t scans_published() const { return published_; }
  std::uint64_t malformed() const { return session_.stream_counters().malformed; }
  std::uint64_t reconnects() const { return session_.counters().reconnects; }
  const core::ClockOffsetEstimator& clock_offset() const { return session_.clock_offset(); }
  const common::MessageSigner& signer() const { return signer_; }

 private:
  // *_mono: monotonic clock (intervals); *_utime: epoch (stamps).
  void carry_out(const core::ScannerSession::Actions& actions, core::TimeUs now_mono);
  void start_connect(core::TimeUs now_mono);
  void send(const std::string& bytes, core::TimeUs now_mono);
  short wait_for_io(core::TimeUs now_mono);  // the connection's revents
  void service_io(short revents);
  void publish_scan(const core::StampedScan& scan);
  void log(const core::ScannerSession::Log& line, core::TimeUs now_mono);
  void update_health(core::TimeUs now_mono);

  lcm::LCM& lcm_;
  const common::Clock& clock_;
  DriverOptions opt_;
  std::string where_;  // host:port
  std::string scan_channel_;
  common::TcpConnection conn_;
  core::ScannerSession session_;
  common::HealthReporter health_;
  common::MessageSigner signer_;
  core::LogRateLimit log_limit_;  // per Log key: one line a second
  std::string read_buf_;
  std::uint64_t published_ = 0;
  std::uint64_t malformed_at_last_publish_ = 0;
};

}  // namespace ssm::scanner_driver
