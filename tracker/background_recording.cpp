#include "background_recording.hpp"

#include <spdlog/spdlog.h>

#include "lcm_convert.hpp"
#include "ssm/common/lcm_decode.hpp"
#include "ssm/common/process.hpp"
#include "tracker_app.hpp"

namespace ssm::tracker {

BackgroundRecording::BackgroundRecording(lcm::LCM& lcm, const common::Clock& clock,
                                         const TrackerConfig& cfg, int frames)
    : lcm_(lcm),
      clock_(clock),
      cfg_(cfg),
      frames_(frames),
      recorder_(cfg.cell),
      health_(lcm, "tracker", "record-background", cfg.health_rate_hz, cfg.channels.health),
      inputs_(make_scan_inputs(cfg_, &health_)) {
  for (const auto& s : cfg_.cell.scanners)
    subs_.push_back(lcm_.subscribe(cfg_.scan_channel(s.id), &BackgroundRecording::on_message, this));
  health_.set_level(ssm::health_t::LEVEL_WARN, "recording background (not tracking)");
}

BackgroundRecording::~BackgroundRecording() {
  for (auto* s : subs_) lcm_.unsubscribe(s);
}

void BackgroundRecording::on_message(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
  ssm::laser_scan_t msg;
  if (!common::decode_lcm(msg, rbuf->data, rbuf->data_size)) {
    ++rejected_;
    health_.count("decode_errors");
    spdlog::warn("{}: message does not decode as laser_scan_t", channel);
    return;
  }
  const core::ScannerConfig* sc = nullptr;
  std::size_t index = 0;
  for (std::size_t i = 0; i < cfg_.cell.scanners.size(); ++i)
    if (cfg_.scan_channel(cfg_.cell.scanners[i].id) == channel) {
      sc = &cfg_.cell.scanners[i];
      index = i;
    }
  if (!sc) return;
  common::SignedInput& input = *inputs_[index];
  if (!input.accept(rbuf, msg, clock_)) {   // counted and logged ("rogue") by the input
    ++rejected_;
    return;
  }
  msg.utime = input.to_local(msg.utime, clock_.now_mono());
  const core::Scan scan = to_scan(msg);
  std::string reason;
  if (msg.scanner_id != sc->id) reason = "scanner_id '" + msg.scanner_id + "'";
  else if (const auto c = core::check_scan(scan, *sc, cfg_.absurd_factor); !c.ok) reason = c.reason;
  else if (last_stamp_.count(sc->id) && scan.stamp_us <= last_stamp_[sc->id])
    reason = "repeated or out-of-order stamp";
  if (!reason.empty()) {
    ++rejected_;
    health_.count("scans_rejected_" + sc->id);
    spdlog::warn("{}: scan seq {} skipped: {}", channel, msg.seq, reason);
    return;
  }
  last_stamp_[sc->id] = scan.stamp_us;
  recorder_.add(scan);
  health_.count("scans_" + sc->id);
}

void BackgroundRecording::step(int timeout_ms) {
  lcm_.handleTimeout(timeout_ms);
  health_.set("frames_recorded", recorder_.min_frames());
  for (const auto& in : inputs_) in->report(health_, clock_.now_mono());
  health_.maybe_publish(clock_);
}

int BackgroundRecording::run(const std::filesystem::path& file) {
  const core::TimeUs start_mono = clock_.now_mono();
  while (!done()) {
    if (common::shutdown_requested()) {
      spdlog::error("interrupted after {} of {} frames; no background written", recorder_.min_frames(), frames_);
      return 1;
    }
    if (core::us_to_s(clock_.now_mono() - start_mono) > cfg_.record_timeout_s) {
      std::string got;
      for (const auto& s : cfg_.cell.scanners)
        got += " " + s.id + "=" + std::to_string(recorder_.frames(s.id));
      spdlog::error("timeout ({} s) recording background: scans per scanner:{} (need {})",
                    cfg_.record_timeout_s, got, frames_);
      return 1;
    }
    step(20);
  }
  save_background(recorder_.result(), file);
  spdlog::info("background of {} frames ({} scans skipped) written to {}", recorder_.min_frames(),
               rejected_, file.string());
  return 0;
}

}  // namespace ssm::tracker
