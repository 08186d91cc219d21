#include "tracker_app.hpp"

#include <spdlog/spdlog.h>

#include <cmath>

#include "ssm/common/process.hpp"

namespace ssm::tracker {

TrackerApp::TrackerApp(lcm::LCM& lcm, const common::Clock& clock, const TrackerConfig& cfg,
                       const core::Background& background, std::unique_ptr<core::Clusterer> clusterer)
    : lcm_(lcm),
      clock_(clock),
      cfg_(cfg),
      engine_(cfg, background, std::move(clusterer)),
      health_(lcm, "tracker", cfg.channels.tracks, cfg.health_rate_hz, cfg.channels.health) {
  // TRACKS leave before the frame's dynamic occlusion is computed: the
  // monitor decides on them (scan-to-command latency); OCCLUSION follows.
  engine_.set_tracks_sink([this](const ssm::track_list_t& m) { lcm_.publish(cfg_.channels.tracks, &m); });
  for (const auto& s : cfg_.cell.scanners) {
    const std::string ch = cfg_.scan_channel(s.id);
    subs_.push_back(lcm_.subscribe(ch, &TrackerApp::on_message, this));
    spdlog::info("tracker '{}': subscribed to {}", engine_.name(), ch);
  }
}

TrackerApp::~TrackerApp() {
  for (auto* s : subs_) lcm_.unsubscribe(s);
}

void TrackerApp::on_message(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
  const core::TimeUs now = clock_.now_utime();
  ssm::laser_scan_t msg;
  if (msg.decode(rbuf->data, 0, static_cast<int>(rbuf->data_size)) < 0) {
    engine_.on_decode_error(channel);
    return;
  }
  engine_.on_scan(msg, channel, now, out_);
  flush();
}

void TrackerApp::flush() {
  for (const auto& m : out_.tracks) lcm_.publish(cfg_.channels.tracks, &m);
  for (const auto& m : out_.occlusion) lcm_.publish(cfg_.channels.occlusion, &m);
  out_.clear();
}

void TrackerApp::update_health(core::TimeUs now_us) {
  for (const auto& [name, total] : engine_.counters()) {
    const double diff = total - reported_[name];
    if (diff != 0.0) health_.count(name, diff);
    reported_[name] = total;
  }
  for (std::size_t i = 0; i < engine_.scanner_ids().size(); ++i) {
    const double age = engine_.scanner_age_s(static_cast<int>(i), now_us);
    health_.set("scan_age_s_" + engine_.scanner_ids()[i], std::isfinite(age) ? age : -1.0);
  }
  health_.set("processing_time_us", engine_.last_processing_time_us());
  health_.set("occlusion_time_us", engine_.last_occlusion_time_us());
  std::string text;
  const int8_t level = engine_.level(now_us, text);
  health_.set_level(level, text);
}

void TrackerApp::step(int timeout_ms) {
  // One wait, then whatever else is queued (bounded so HEALTH and polls keep going).
  if (lcm_.handleTimeout(timeout_ms) > 0)
    for (int i = 0; i < 64 && lcm_.handleTimeout(0) > 0; ++i) {
    }
  const core::TimeUs now = clock_.now_utime();
  engine_.poll(now, out_);
  flush();
  update_health(now);
  health_.maybe_publish(now);
}

int TrackerApp::run() {
  while (!common::shutdown_requested()) step(5);
  return 0;
}

}  // namespace ssm::tracker
