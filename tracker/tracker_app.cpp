#include "tracker_app.hpp"

#include <spdlog/spdlog.h>

#include <cmath>

#include "ssm/common/lcm_decode.hpp"
#include "ssm/common/process.hpp"

namespace ssm::tracker {

std::vector<std::unique_ptr<common::SignedInput>> make_scan_inputs(const TrackerConfig& cfg,
                                                                   common::HealthReporter* health) {
  std::vector<std::unique_ptr<common::SignedInput>> inputs;
  for (const auto& s : cfg.cell.scanners)
    inputs.push_back(std::make_unique<common::SignedInput>(cfg.scan_channel(s.id), cfg.scan_input_auth(s.id), health,
                                                           "scan_" + s.id + "_"));
  return inputs;
}

std::optional<std::string> scan_input_fault(const std::vector<std::unique_ptr<common::SignedInput>>& inputs,
                                            core::TimeUs now_mono, core::DurationUs hold_us) {
  std::string text;
  for (const auto& in : inputs) {
    if (in->rogue(now_mono, hold_us)) text += (text.empty() ? "" : "; ") + in->rogue_reason();
    if (const auto skew = in->skew_fault(now_mono)) text += (text.empty() ? "" : "; ") + *skew;
  }
  if (text.empty()) return std::nullopt;
  return text;
}

TrackerApp::TrackerApp(lcm::LCM& lcm, const common::Clock& clock, const TrackerConfig& cfg,
                       const core::Background& background, std::unique_ptr<core::Clusterer> clusterer)
    : lcm_(lcm),
      clock_(clock),
      cfg_(cfg),
      engine_(cfg, background, std::move(clusterer)),
      health_(lcm, "tracker", cfg.channels.tracks, cfg.health_rate_hz, cfg.channels.health),
      // A restarted tracker continues above its old sequence numbers: start at the start-up time in us.
      signer_(cfg.signing.sender, cfg.signing.key, clock.now_utime()),
      inputs_(make_scan_inputs(cfg_, &health_)),
      hold_us_(core::s_to_us(cfg.scan_auth.hold_s)) {
  // TRACKS leave before the frame's dynamic occlusion is computed: the
  // monitor decides on them (scan-to-command latency); OCCLUSION follows.
  engine_.set_tracks_sink(
      [this](ssm::track_list_t& m) { signer_.publish(lcm_, cfg_.channels.tracks, m, clock_.now_utime()); });
  for (std::size_t i = 0; i < cfg_.cell.scanners.size(); ++i) {
    const std::string ch = cfg_.scan_channel(cfg_.cell.scanners[i].id);
    input_of_channel_[ch] = i;
    subs_.push_back(lcm_.subscribe(ch, &TrackerApp::on_message, this));
    spdlog::info("tracker '{}': subscribed to {} (accepting sender '{}')", engine_.name(), ch,
                 inputs_[i]->auth().sender);
  }
  health_.set("input_fault", 0.0);
  health_.count("frames_input_fault", 0.0);
}

TrackerApp::~TrackerApp() {
  for (auto* s : subs_) lcm_.unsubscribe(s);
}

void TrackerApp::on_message(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
  const core::TimeUs now_mono = clock_.now_mono();
  ssm::laser_scan_t msg;
  if (!common::decode_lcm(msg, rbuf->data, rbuf->data_size)) {
    engine_.on_decode_error(channel);
    return;
  }
  const auto it = input_of_channel_.find(channel);
  if (it == input_of_channel_.end()) return;   // not subscribed
  common::SignedInput& input = *inputs_[it->second];
  const bool accepted = input.accept(rbuf, msg, clock_);
  // A rejection faults the very next list (and the current frame's, if this releases one).
  update_input_fault(now_mono);
  if (!accepted) return;   // never enters the pipeline
  // Onto this host's clock: TRACKS utimes (and the frame assembly) compare with our own now.
  engine_.on_scan(msg, channel, now_mono, out_, input.to_local(msg.utime, now_mono));
  flush();
}

void TrackerApp::update_input_fault(core::TimeUs now_mono) {
  auto fault = scan_input_fault(inputs_, now_mono, hold_us_);
  const bool was = engine_.input_fault().has_value();
  if (fault && !was) spdlog::error("TRACKS FAULT while the scan input cannot be trusted: {}", *fault);
  if (!fault && was) spdlog::info("scan inputs trusted again: TRACKS no longer FAULT for them");
  engine_.set_input_fault(std::move(fault));
}

void TrackerApp::flush() {
  const core::TimeUs now_utime = clock_.now_utime();
  for (auto& m : out_.tracks) signer_.publish(lcm_, cfg_.channels.tracks, m, now_utime);
  for (auto& m : out_.occlusion) signer_.publish(lcm_, cfg_.channels.occlusion, m, now_utime);
  out_.clear();
}

void TrackerApp::update_health(core::TimeUs now_mono) {
  for (const auto& [name, total] : engine_.counters()) {
    const double diff = total - reported_[name];
    if (diff != 0.0) health_.count(name, diff);
    reported_[name] = total;
  }
  for (std::size_t i = 0; i < engine_.scanner_ids().size(); ++i) {
    const double age = engine_.scanner_age_s(static_cast<int>(i), now_mono);
    health_.set("scan_age_s_" + engine_.scanner_ids()[i], std::isfinite(age) ? age : -1.0);
  }
  for (const auto& in : inputs_) in->report(health_, now_mono);
  health_.set("input_fault", engine_.input_fault() ? 1.0 : 0.0);
  health_.set("processing_time_us", engine_.last_processing_time_us());
  health_.set("occlusion_time_us", engine_.last_occlusion_time_us());
  std::string text;
  const int8_t level = engine_.level(now_mono, text);
  health_.set_level(level, text);
}

void TrackerApp::step(int timeout_ms) {
  // One wait, then whatever else is queued (bounded so HEALTH and polls keep going).
  if (lcm_.handleTimeout(timeout_ms) > 0)
    for (int i = 0; i < 64 && lcm_.handleTimeout(0) > 0; ++i) {
    }
  const core::TimeUs now_mono = clock_.now_mono();
  update_input_fault(now_mono);
  engine_.poll(now_mono, clock_.now_utime(), out_);
  flush();
  update_health(now_mono);
  health_.maybe_publish(clock_);
}

int TrackerApp::run() {
  while (!common::shutdown_requested()) step(5);
  return 0;
}

}  // namespace ssm::tracker
