#include "ssm/core/devices/scip2_link.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <numbers>
#include <utility>

#include "ssm/core/base/device_clock.hpp"
#include "ssm/core/devices/scip2.hpp"

namespace ssm::core::inline devices {

namespace {

constexpr std::int64_t kClockRangeMs = std::int64_t{1} << 24;

class Scip2Link final : public ScannerLink {
 public:
  explicit Scip2Link(bool intensities) : intensities_(intensities) {}

  ScanProtocol protocol() const override { return ScanProtocol::kScip2; }
  std::vector<std::string> start() override {
    framer_.reset();
    params_.reset();
    pending_.clear();
    have_stamp_ = false;
    scan_counter_ = 0;
    return {"QT\n", "VV\n", "PP\n"};
  }
  void feed(std::string_view bytes) override { framer_.feed(bytes); }
  std::optional<LinkEvent> next() override {
    if (!pending_.empty()) {
      LinkEvent ev = std::move(pending_.front());
      pending_.pop_front();
      return ev;
    }
    while (auto block = framer_.next()) {
      ++c_.telegrams;
      if (!block->error.empty()) return malformed(std::move(block->error));
      if (auto ev = handle(block->text)) return ev;
    }
    return std::nullopt;
  }
  std::string stop_request() const override { return "QT\n"; }
  LinkCounters counters() const override {
    LinkCounters c = c_;
    c.garbage_bytes = framer_.counters().garbage_bytes;
    return c;
  }
  std::int64_t device_clock_range_us() const override { return DeviceClockUnwrapper::kRange24MsUs; }

 private:
  LinkEvent malformed(std::string what) {
    ++c_.malformed;
    return LinkError{std::move(what)};
  }
  LinkEvent answer(std::string text, bool device_error) {
    ++c_.other;
    if (device_error) ++c_.device_errors;
    return LinkAnswer{std::move(text), device_error};
  }

  std::optional<LinkEvent> handle(std::string_view text) {
    const std::string_view echo = text.substr(0, text.find('\n'));
    const std::string_view code = scip2::command_code(echo);
    std::string why;
    const auto reply = scip2::split_reply(text, scip2::parameter_command(code), why);
    if (!reply) return malformed(std::string(echo.substr(0, scip2::kMaxEchoBytes)) + ": " + why);
    const bool scan_code = code == "MD" || code == "ME";
    if (scan_code && reply->status == "99") return scan(*reply);
    // BM 02: the laser was already on, not a refusal.
    const bool ok = reply->status == "00" || (code == "BM" && reply->status == "02");
    if (!ok) return answer(std::string(echo) + ": status " + std::string(reply->status), true);
    if (code == "PP") return parameters(*reply);
    std::string text_out(echo);
    for (const std::string_view l : reply->lines) text_out.append(" ").append(l);
    return answer(std::move(text_out), false);
  }

  LinkEvent parameters(const scip2::Reply& reply) {
    std::string why;
    auto p = scip2::parse_parameters(reply.lines, why);
    if (!p) return malformed(std::move(why));
    request_ = scip2::ScanCommand{intensities_, p->amin, p->amax, 1, 0, 0};
    params_ = std::move(*p);
    pending_.emplace_back(LinkSend{scip2::format_scan_command(request_)});
    const scip2::Parameters& q = *params_;
    return answer("PP: " + q.model + ", steps " + std::to_string(q.amin) + ".." + std::to_string(q.amax) + " front " +
                      std::to_string(q.afrt) + " of " + std::to_string(q.ares) + ", " + std::to_string(q.dmin_mm) +
                      ".." + std::to_string(q.dmax_mm) + " mm, " + std::to_string(q.scan_rpm) + " rpm",
                  false);
  }

  LinkEvent scan(const scip2::Reply& reply) {
    // Scans before the PP answer (a stream a previous client left running) cannot be placed.
    if (!params_) return answer(std::string(reply.echo) + ": scan before the parameters, ignored", false);
    std::string why;
    if (!scip2::decode_scan(reply, data_, why)) return malformed(std::string(reply.echo) + ": " + why);
    const scip2::ScanCommand& e = data_.echo;
    if (e.intensities != request_.intensities || e.start_step != request_.start_step ||
        e.end_step != request_.end_step || e.cluster != request_.cluster || e.interval != request_.interval)
      return malformed(std::string(reply.echo) + ": echo does not match the request " +
                       scip2::format_scan_command(request_).substr(0, 15));
    const scip2::Parameters& p = *params_;
    const double step_rad = 2.0 * std::numbers::pi / p.ares;
    const double turn_s = p.scan_rpm > 0 ? 60.0 / p.scan_rpm : 0.0;
    DeviceScan s;
    s.angle_min_rad = (e.start_step - p.afrt) * step_rad;
    s.angle_increment_rad = e.cluster * step_rad;
    s.scan_time_s = turn_s * (e.interval + 1);
    s.range_min_m = p.dmin_mm * 1e-3;
    s.range_max_m = p.dmax_mm * 1e-3;
    const auto dmin = static_cast<std::uint32_t>(p.dmin_mm), dmax = static_cast<std::uint32_t>(p.dmax_mm);
    s.ranges_m.resize(data_.ranges_mm.size());
    for (std::size_t i = 0; i < data_.ranges_mm.size(); ++i) {
      const std::uint32_t mm = data_.ranges_mm[i];
      s.ranges_m[i] = mm < dmin || mm > dmax ? 0.0f : static_cast<float>(mm) * 1e-3f;
    }
    s.intensities.assign(data_.intensities.begin(), data_.intensities.end());
    // The timestamp is the scan's measurement time; the block leaves when
    // the sweep over the requested steps has ended (docs/scanners/scip2.md).
    s.device_scan_us = std::int64_t{data_.timestamp_ms} * 1000;
    const double sweep_s = turn_s * (e.end_step - e.start_step) / p.ares;
    s.device_transmission_us =
        (s.device_scan_us + std::llround(sweep_s * 1e6)) % DeviceClockUnwrapper::kRange24MsUs;
    // SCIP numbers no scans: count device periods between timestamps, so a
    // lost scan shows as a counter gap.
    if (have_stamp_) {
      const std::int64_t d_ms = (data_.timestamp_ms - last_stamp_ms_ + kClockRangeMs) % kClockRangeMs;
      const double period_ms = s.scan_time_s * 1e3;
      scan_counter_ += period_ms > 0.0 ? static_cast<std::uint32_t>(std::max<long long>(1, std::llround(d_ms / period_ms))) : 1u;
    }
    have_stamp_ = true;
    last_stamp_ms_ = data_.timestamp_ms;
    s.scan_counter = scan_counter_;
    s.telegram_counter = static_cast<std::uint32_t>(c_.telegrams);
    ++c_.scans;
    return s;
  }

  bool intensities_;
  scip2::Framer framer_;
  std::optional<scip2::Parameters> params_;
  scip2::ScanCommand request_;
  scip2::ScanData data_;  // reused: no allocation per scan beyond the DeviceScan
  std::deque<LinkEvent> pending_;
  bool have_stamp_ = false;
  std::int64_t last_stamp_ms_ = 0;
  std::uint32_t scan_counter_ = 0;
  LinkCounters c_;
};

}  // namespace

std::unique_ptr<ScannerLink> make_scip2_link(bool intensities) { return std::make_unique<Scip2Link>(intensities); }

}  // namespace ssm::core::devices
