#include "ssm/core/devices/scanner_session.hpp"

#include <algorithm>
#include <cstdio>
#include <utility>


namespace ssm::core::inline devices {

namespace {

// Arrivals further apart than this many scan periods are a gap.
constexpr double kGapPeriods = 2.5;

std::string fixed(double v, int digits) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

}  // namespace

ScannerSession::ScannerSession(ScannerSessionConfig config, TimeUs now_mono_us)
    : cfg_(std::move(config)),
      backoff_(cfg_.backoff_initial_us, cfg_.backoff_max_us),
      link_(make_scanner_link(cfg_.protocol)),
      offset_(cfg_.max_drift_ppm),
      unwrap_(link_->device_clock_range_us()),
      next_attempt_mono_us_(now_mono_us),
      disconnected_since_mono_us_(now_mono_us) {}

ScannerSession::Actions ScannerSession::tick(TimeUs now_mono_us) {
  Actions out;
  if (state_ == State::kWaiting && now_mono_us >= next_attempt_mono_us_) {
    state_ = State::kConnecting;
    out.emplace_back(Connect{});
  } else if (state_ == State::kStreaming && now_mono_us - last_bytes_mono_us_ > cfg_.stream_timeout_us) {
    lost(cfg_.endpoint + ": no data for " + fixed(us_to_s(cfg_.stream_timeout_us), 1) + " s", now_mono_us, out);
  }
  return out;
}

ScannerSession::Actions ScannerSession::on_connected(TimeUs now_mono_us) {
  Actions out;
  if (state_ != State::kConnecting) return out;
  const bool again = ever_connected_;
  if (again) ++c_.reconnects;
  ever_connected_ = true;
  state_ = State::kStreaming;
  last_error_.clear();
  last_bytes_mono_us_ = now_mono_us;
  // Possibly a restarted device: its byte stream and clock start over.
  unwrap_.reset();
  offset_ = ClockOffsetEstimator(cfg_.max_drift_ppm);
  have_seq_ = false;
  for (std::string& request : link_->start()) out.emplace_back(Send{std::move(request)});
  out.emplace_back(Log{LogLevel::kInfo, {},
                       cfg_.endpoint + ": connected, speaking " + std::string(to_string(link_->protocol())) +
                           (again ? " (after " + fixed(us_to_s(now_mono_us - disconnected_since_mono_us_), 2) +
                                        " s down)"
                                  : "")});
  return out;
}

ScannerSession::Actions ScannerSession::on_disconnected(const std::string& reason, TimeUs now_mono_us) {
  Actions out;
  if (state_ == State::kStreaming) {
    lost(reason, now_mono_us, out);
  } else if (state_ == State::kConnecting) {
    ++c_.connect_failures;
    next_attempt_mono_us_ = backoff_.failed(now_mono_us);
    state_ = State::kWaiting;
    // One line per outage and per change of reason, not one per attempt.
    if (reason != last_error_ || backoff_.failures() == 1)
      out.emplace_back(Log{LogLevel::kWarn, {},
                           reason + " (retry in " + fixed(us_to_s(next_attempt_mono_us_ - now_mono_us), 1) + " s)"});
    last_error_ = reason;
  }
  return out;
}

void ScannerSession::lost(const std::string& reason, TimeUs now_mono_us, Actions& out) {
  ++c_.disconnects;
  last_error_ = reason;
  state_ = State::kWaiting;
  disconnected_since_mono_us_ = now_mono_us;
  // The first retry comes quickly (a restarted device); repeated failures back off from there.
  backoff_.succeeded();
  next_attempt_mono_us_ = backoff_.failed(now_mono_us);
  out.emplace_back(Log{LogLevel::kWarn, {}, "connection lost: " + reason});
  out.emplace_back(Disconnect{reason});
}

std::string ScannerSession::stop_request() const { return link_->stop_request(); }

ScannerSession::Actions ScannerSession::on_bytes(std::string_view bytes, TimeUs arrival_mono_us,
                                                 TimeUs arrival_utime) {
  Actions out;
  if (state_ != State::kStreaming) return out;
  last_bytes_mono_us_ = arrival_mono_us;
  link_->feed(bytes);
  while (auto ev = link_->next()) {
    if (auto* scan = std::get_if<DeviceScan>(&*ev)) {
      StampedScan s = stamp(std::move(*scan), arrival_mono_us, arrival_utime);
      if (s.gap_s > 0.0)
        out.emplace_back(Log{LogLevel::kInfo, {}, cfg_.endpoint + ": scans resumed after a " + fixed(s.gap_s, 3) + " s gap"});
      out.emplace_back(PublishScan{std::move(s)});
    } else if (const auto* err = std::get_if<LinkError>(&*ev)) {
      out.emplace_back(Log{LogLevel::kWarn, "malformed",
                           cfg_.endpoint + ": malformed telegram skipped (" +
                               std::to_string(link_->counters().malformed) + " so far): " + err->what});
    } else if (auto* send = std::get_if<LinkSend>(&*ev)) {
      out.emplace_back(Send{std::move(send->bytes)});
    } else if (const auto* other = std::get_if<LinkAnswer>(&*ev)) {
      const bool device_error = other->device_error;
      out.emplace_back(Log{device_error ? LogLevel::kWarn : LogLevel::kDebug, device_error ? "device_error" : "answer",
                           cfg_.endpoint + (device_error ? ": device error answer '" : ": answer '") +
                               other->text.substr(0, 60) + "'"});
    }
  }
  return out;
}

StampedScan ScannerSession::stamp(DeviceScan scan, TimeUs arrival_mono_us, TimeUs arrival_utime) {
  // The scan time is unwrapped, the transmission time follows it modulo the device clock's range.
  const TimeUs device_scan_us = unwrap_.unwrap(scan.device_scan_us);
  const TimeUs device_tx_us = unwrap_.later(device_scan_us, scan.device_scan_us, scan.device_transmission_us);
  offset_.update(device_tx_us, arrival_mono_us);
  epoch_minus_mono_us_ = arrival_utime - arrival_mono_us;

  StampedScan out;
  out.host_utime = offset_.to_host(device_scan_us) + epoch_minus_mono_us_;
  out.device_us = device_scan_us;
  if (scan.scan_time_s > 0.0) period_s_ = scan.scan_time_s;
  if (have_seq_ && scan.scan_counter != last_seq_ + 1) ++c_.seq_gaps;
  have_seq_ = true;
  last_seq_ = scan.scan_counter;
  if (have_scan_) {
    const double gap_s = us_to_s(arrival_mono_us - last_scan_mono_us_);
    if (gap_s > kGapPeriods * period_s_) {
      ++c_.scan_gaps;
      c_.last_gap_s = gap_s;
      c_.max_gap_s = std::max(c_.max_gap_s, gap_s);
      out.gap_s = gap_s;
    }
  }
  last_scan_mono_us_ = arrival_mono_us;
  have_scan_ = true;
  backoff_.succeeded();
  ++c_.scans;
  out.scan = std::move(scan);
  return out;
}

double ScannerSession::scan_age_s(TimeUs now_mono_us) const {
  return have_scan_ ? us_to_s(now_mono_us - last_scan_mono_us_) : -1.0;
}

}  // namespace ssm::core::devices
