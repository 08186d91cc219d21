#include "driver_app.hpp"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>

#include "lcm_convert.hpp"
#include "ssm/core/devices/cola_a.hpp"

namespace ssm::scanner_driver {

namespace cola = core::cola;

DriverApp::DriverApp(lcm::LCM& lcm, const common::Clock& clock, DriverOptions options)
    : lcm_(lcm),
      clock_(clock),
      opt_(std::move(options)),
      scan_channel_(opt_.scan_channel()),
      offset_(opt_.max_drift_ppm),
      backoff_(core::s_to_us(opt_.backoff_initial_s), core::s_to_us(opt_.backoff_max_s)),
      health_(lcm, "scanner_driver", opt_.id, opt_.health_rate_hz),
      // A restarted driver continues above its old sequence numbers: it starts at its start-up time in us.
      signer_(opt_.sender_name(), opt_.key, clock.now_utime()) {
  disconnected_since_mono_ = clock_.now_mono();
  for (const char* name : {"scans_published", "malformed_telegrams", "reconnects", "connect_failures",
                           "disconnects", "seq_gaps", "scan_gaps"})
    health_.count(name, 0.0);
  health_.set_level(ssm::health_t::LEVEL_ERROR, "not connected yet");
}

void DriverApp::run_once() {
  const core::TimeUs now_mono = clock_.now_mono();
  if (!client_.open()) {
    if (now_mono >= next_attempt_mono_) {
      try_connect(now_mono);
    } else {
      // Sleep until the next attempt (or poll_ms), publishing HEALTH meanwhile.
      const auto wait_ms = std::clamp<core::DurationUs>((next_attempt_mono_ - now_mono) / 1000, 1, opt_.poll_ms);
      ::usleep(static_cast<useconds_t>(wait_ms * 1000));
    }
  } else {
    const auto bytes = client_.read(opt_.poll_ms);
    const core::TimeUs arrival_utime = clock_.now_utime();
    const core::TimeUs arrival_mono = clock_.now_mono();
    if (!bytes) {
      lose_connection(arrival_mono, client_.error());
    } else if (!bytes->empty()) {
      last_bytes_mono_ = arrival_mono;
      handle_bytes(*bytes, arrival_utime, arrival_mono);
    } else if (core::us_to_s(arrival_mono - last_bytes_mono_) > opt_.stream_timeout_s) {
      lose_connection(arrival_mono, "no data for " + std::to_string(opt_.stream_timeout_s) + " s");
    }
  }
  update_health(clock_.now_mono());
}

void DriverApp::try_connect(core::TimeUs now_mono) {
  if (!client_.connect(opt_.host, opt_.port, opt_.connect_timeout_ms) ||
      !client_.send_all(cola::frame("sEN LMDscandata 1"), opt_.connect_timeout_ms)) {
    health_.count("connect_failures");
    const core::TimeUs next = backoff_.failed(clock_.now_mono());
    if (client_.error() != last_error_ || backoff_.failures() == 1)
      spdlog::warn("{}:{}: {} (retry in {:.1f} s)", opt_.host, opt_.port, client_.error(), core::us_to_s(next - now_mono));
    last_error_ = client_.error();
    next_attempt_mono_ = next;
    client_.close();
    return;
  }
  const core::TimeUs t = clock_.now_mono();
  if (ever_connected_) {
    ++reconnects_;
    health_.count("reconnects");
  }
  spdlog::info("{}:{}: connected, streaming LMDscandata to {}{}", opt_.host, opt_.port, scan_channel_,
               ever_connected_ ? fmt::format(" (after {:.2f} s down)", core::us_to_s(t - disconnected_since_mono_)) : "");
  ever_connected_ = true;
  last_error_.clear();
  last_bytes_mono_ = t;
  // A new session may be a restarted device: its clock and byte stream start over.
  stream_.reset();
  unwrap_.reset();
  offset_ = core::ClockOffsetEstimator(opt_.max_drift_ppm);
  have_seq_ = false;
}

void DriverApp::lose_connection(core::TimeUs now_mono, const std::string& why) {
  spdlog::warn("{}:{}: connection lost: {}", opt_.host, opt_.port, why);
  client_.close();
  health_.count("disconnects");
  last_error_ = why;
  disconnected_since_mono_ = now_mono;
  // The first retry comes quickly (a restarted device); repeated failures back off.
  backoff_.succeeded();
  next_attempt_mono_ = backoff_.failed(now_mono);
  update_health(now_mono);
  health_.publish(clock_.now_utime(), now_mono);  // the gap shows at once, not at the next tick
}

void DriverApp::handle_bytes(const std::string& bytes, core::TimeUs arrival_utime, core::TimeUs arrival_mono) {
  stream_.feed(bytes);
  while (auto ev = stream_.next()) {
    if (auto* scan = std::get_if<cola::DecodedScan>(&*ev)) {
      publish_scan(*scan, arrival_utime, arrival_mono);
    } else if (auto* err = std::get_if<cola::ParseError>(&*ev)) {
      const auto n = stream_.counters().malformed;
      if (n <= 10 || n % 100 == 0) spdlog::warn("{}:{}: malformed telegram #{} skipped: {}", opt_.host, opt_.port, n, err->what);
    } else if (auto* other = std::get_if<cola::OtherTelegram>(&*ev)) {
      if (other->text.rfind("sFA", 0) == 0)
        spdlog::warn("{}:{}: device error answer '{}'", opt_.host, opt_.port, other->text.substr(0, 60));
      else
        spdlog::debug("{}:{}: '{}'", opt_.host, opt_.port, other->text.substr(0, 60));
    }
  }
}

void DriverApp::publish_scan(const cola::DecodedScan& scan, core::TimeUs arrival_utime, core::TimeUs arrival_mono) {
  // Device times are 32-bit; the scan time is unwrapped, the transmission time
  // follows it modulo 2^32. The offset is estimated from the transmission time
  // (closest to the arrival), then applied to the measurement time.
  const auto raw_scan = static_cast<std::uint32_t>(scan.device_scan_us);
  const core::TimeUs device_scan_us = unwrap_.unwrap(raw_scan);
  const core::TimeUs device_tx_us = core::DeviceClockUnwrapper::later(
      device_scan_us, raw_scan, static_cast<std::uint32_t>(scan.device_transmission_us));
  // Mapped onto the host's monotonic clock (so that a wall-clock step never
  // disturbs the drift-tracking estimate), then onto the epoch clock as it
  // reads now: utime is compared with other hosts' stamps (docs/time.md).
  offset_.update(device_tx_us, arrival_mono);
  epoch_minus_mono_us_ = arrival_utime - arrival_mono;
  const ScanStamp stamp{offset_.to_host(device_scan_us) + epoch_minus_mono_us_, device_scan_us};

  if (scan.scan_time_s > 0.0) period_s_ = scan.scan_time_s;
  if (have_seq_ && scan.scan_counter != last_seq_ + 1) health_.count("seq_gaps");
  have_seq_ = true;
  last_seq_ = scan.scan_counter;
  if (have_scan_) {
    const double gap_s = core::us_to_s(arrival_mono - last_scan_mono_);
    if (gap_s > 2.5 * period_s_) {
      health_.count("scan_gaps");
      last_gap_s_ = gap_s;
      max_gap_s_ = std::max(max_gap_s_, gap_s);
      spdlog::info("{}:{}: scans resumed after a {:.3f} s gap", opt_.host, opt_.port, gap_s);
    }
  }
  last_scan_mono_ = arrival_mono;
  have_scan_ = true;
  backoff_.succeeded();

  ssm::laser_scan_t msg = to_lcm(scan, opt_.id, stamp);
  signer_.publish(lcm_, scan_channel_, msg, clock_.now_utime());
  ++published_;
  health_.count("scans_published");
}

void DriverApp::update_health(core::TimeUs now_mono) {
  const auto c = stream_.counters();
  health_.count("malformed_telegrams", static_cast<double>(c.malformed - malformed_reported_));
  malformed_reported_ = c.malformed;
  const double scan_age_s = have_scan_ ? core::us_to_s(now_mono - last_scan_mono_) : -1.0;
  health_.set("connected", client_.open() ? 1.0 : 0.0);
  health_.set("scan_age_s", scan_age_s);
  health_.set("last_gap_s", last_gap_s_);
  health_.set("max_gap_s", max_gap_s_);
  health_.set("clock_offset_us", static_cast<double>(offset_.offset_us() + epoch_minus_mono_us_));
  health_.set("clock_resets", static_cast<double>(offset_.resets() + unwrap_.restarts()));
  health_.set("garbage_bytes", static_cast<double>(c.garbage_bytes));
  health_.set("device_errors", static_cast<double>(c.device_errors));
  health_.set("expected_rate_hz", period_s_ > 0 ? 1.0 / period_s_ : 0.0);

  const std::string where = opt_.host + ":" + std::to_string(opt_.port);
  if (!client_.open()) {
    health_.set_level(ssm::health_t::LEVEL_ERROR,
                      fmt::format("disconnected from {} for {:.1f} s ({}); retry in {:.1f} s", where,
                                  core::us_to_s(now_mono - disconnected_since_mono_), last_error_,
                                  std::max(0.0, core::us_to_s(next_attempt_mono_ - now_mono))));
  } else if (scan_age_s < 0 || scan_age_s > 3.0 * period_s_) {
    health_.set_level(ssm::health_t::LEVEL_ERROR,
                      scan_age_s < 0 ? "connected to " + where + ", no scan yet"
                                     : fmt::format("connected to {}, no scan for {:.2f} s", where, scan_age_s));
  } else if (c.malformed > malformed_at_last_publish_) {
    health_.set_level(ssm::health_t::LEVEL_WARN, fmt::format("streaming from {}; {} malformed telegrams skipped", where, c.malformed));
  } else {
    health_.set_level(ssm::health_t::LEVEL_OK, "streaming from " + where);
  }
  if (health_.maybe_publish(clock_.now_utime(), now_mono)) malformed_at_last_publish_ = c.malformed;
}

void DriverApp::stop() {
  if (client_.open()) client_.send_all(cola::frame("sEN LMDscandata 0"), 100);
  client_.close();
}

}  // namespace ssm::scanner_driver
