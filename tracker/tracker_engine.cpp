#include "tracker_engine.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "frame_timer.hpp"
#include "lcm_convert.hpp"

namespace ssm::tracker {

namespace {

std::vector<std::string> ids_of(const core::CellConfig& cell) {
  std::vector<std::string> ids;
  for (const auto& s : cell.scanners) ids.push_back(s.id);
  return ids;
}

std::string seconds(double s) {
  if (!std::isfinite(s)) return "ever";
  std::ostringstream o;
  o.precision(2);
  o << std::fixed << s << " s";
  return o.str();
}

}  // namespace

TrackerEngine::TrackerEngine(const TrackerConfig& cfg, const core::Background& background,
                             std::unique_ptr<core::Clusterer> clusterer)
    : cfg_(cfg),
      pipeline_(cfg.cell, background, cfg.pipeline, std::move(clusterer)),
      assembler_(ids_of(cfg.cell), cfg.assembler) {
  last_reject_.resize(cfg_.cell.scanners.size());
  last_reject_us_.assign(cfg_.cell.scanners.size(), 0);
  for (const auto& s : cfg_.cell.scanners) {
    counters_["scans_" + s.id] = 0;
    counters_["scans_rejected_" + s.id] = 0;
  }
  counters_["frames"] = 0;
  counters_["frames_degraded"] = 0;
  counters_["fault_lists"] = 0;
  counters_["frames_input_fault"] = 0;
}

void TrackerEngine::on_decode_error(const std::string& channel) {
  count("decode_errors");
  spdlog::warn("{}: message does not decode as laser_scan_t", channel);
}

void TrackerEngine::on_scan(const ssm::laser_scan_t& msg, const std::string& channel,
                            core::TimeUs arrival_us, EngineOutput& out, std::optional<core::TimeUs> local_utime) {
  if (first_poll_us_ == 0) first_poll_us_ = arrival_us;
  int i = -1;
  for (std::size_t k = 0; k < cfg_.cell.scanners.size(); ++k)
    if (cfg_.scan_channel(cfg_.cell.scanners[k].id) == channel) i = static_cast<int>(k);
  if (i < 0) {
    count("scans_unknown_channel");
    return;
  }
  // Frames whose wait expired before this scan arrived go first.
  assembler_.poll(arrival_us, ready_);
  const core::ScannerConfig& sc = cfg_.cell.scanners[i];
  std::string reason;
  std::string kind = "bad";
  core::Scan scan = to_scan(msg);
  if (local_utime) {
    scan.sender_stamp_us = scan.stamp_us;
    scan.stamp_us = *local_utime;
  }
  if (msg.scanner_id != sc.id) {
    reason = "scanner_id '" + msg.scanner_id + "' on " + channel;
  } else if (const auto check = core::check_scan(scan, sc, cfg_.absurd_factor); !check.ok) {
    reason = check.reason;
  } else {
    const auto r = assembler_.add(std::move(scan), arrival_us, ready_);
    if (r == core::AddResult::accepted) {
      count("scans_" + sc.id);
      last_reject_[i].clear();
      last_usable_us_ = arrival_us;
    } else {
      reason = std::string(core::to_string(r)) + " " + std::to_string(msg.utime);
      kind = r == core::AddResult::duplicate ? "duplicate" : "out_of_order";
    }
  }
  if (!reason.empty()) {
    count("scans_rejected");
    count("scans_rejected_" + sc.id);
    count("scans_" + kind + "_" + sc.id);
    const double n = counters_["scans_rejected_" + sc.id];
    if (n <= 5 || std::fmod(n, 100.0) == 0.0)
      spdlog::warn("{}: scan seq {} rejected ({} so far): {}", channel, msg.seq, n, reason);
    last_reject_[i] = reason;
    last_reject_us_[i] = arrival_us;
  }
  for (const auto& f : ready_) process(f, arrival_us, out);
  ready_.clear();
}

void TrackerEngine::poll(core::TimeUs now_us, core::TimeUs now_utime, EngineOutput& out) {
  if (first_poll_us_ == 0) first_poll_us_ = now_us;
  assembler_.poll(now_us, ready_);
  for (const auto& f : ready_) process(f, now_us, out);
  ready_.clear();
  const core::TimeUs since = std::max(last_usable_us_, first_poll_us_);
  const bool silent = core::us_to_s(now_us - since) > cfg_.assembler.silent_timeout_s;
  // An input fault with frames flowing is in their status; without frames it
  // still has to reach the consumers at the fault period.
  const bool input_fault_due =
      input_fault_ && (last_list_us_ == 0 || core::us_to_s(now_us - last_list_us_) >= cfg_.fault_period_s);
  if (!silent && !input_fault_due) return;
  if (last_fault_us_ != 0 && core::us_to_s(now_us - last_fault_us_) < cfg_.fault_period_s) return;
  last_fault_us_ = now_us;
  std::string text;
  if (input_fault_) text = *input_fault_;
  if (silent) {
    text += (text.empty() ? "" : "; ") + std::string("no usable scan for ") + seconds(core::us_to_s(now_us - since));
    for (std::size_t k = 0; k < cfg_.cell.scanners.size(); ++k)
      text += "; " + missing_text(static_cast<int>(k), now_us);
  }
  TrackListHeader h{now_utime, name(), seq_++, ssm::track_list_t::STATUS_FAULT, std::move(text)};
  count("fault_lists");
  last_list_us_ = now_us;
  out.tracks.push_back(to_track_list(h, nullptr, {}));
}

void TrackerEngine::publish_tracks(ssm::track_list_t&& m, EngineOutput& out) {
  if (tracks_sink_) {
    tracks_sink_(m);   // published now; the frame's occlusion follows it
  } else {
    out.tracks.push_back(std::move(m));
  }
}

std::string TrackerEngine::missing_text(int i, core::TimeUs now_us) const {
  const std::string& id = cfg_.cell.scanners[i].id;
  const bool rejected_recently =
      !last_reject_[i].empty() &&
      core::us_to_s(now_us - last_reject_us_[i]) <= cfg_.assembler.silent_timeout_s;
  std::string t;
  if (assembler_.silent(i, now_us) || !std::isfinite(assembler_.age_s(i, now_us)))
    t = id + " silent (no usable scan for " + seconds(assembler_.age_s(i, now_us)) + ")";
  else
    t = id + " missing from this frame";
  if (rejected_recently) t += ", last scan rejected: " + last_reject_[i];
  return t;
}

void TrackerEngine::process(const core::Frame& frame, core::TimeUs now_us, EngineOutput& out) {
  if (frame.stamp_us <= last_frame_stamp_us_) {
    // A late frame (its newest scan older than the last frame's): the tracks
    // have moved on; counted and dropped.
    count("frames_stale_dropped");
    return;
  }
  last_frame_stamp_us_ = frame.stamp_us;
  const FrameTimer timer(measure_processing_time_);
  pipeline_.process_tracks(frame);

  std::string missing;
  for (std::size_t k = 0; k < frame.scans.size(); ++k)
    if (!frame.scans[k]) missing += (missing.empty() ? "" : "; ") + missing_text(static_cast<int>(k), now_us);
  degraded_ = !missing.empty();
  degraded_text_ = missing;
  TrackListHeader h{frame.stamp_us, name(), seq_++, ssm::track_list_t::STATUS_OK, "ok"};
  if (degraded_) {
    h.status = ssm::track_list_t::STATUS_DEGRADED;
    h.status_text = "degraded: " + missing;
  }
  if (input_fault_) {
    // The tracks go on (they are right once the input is trusted again), but
    // no consumer may decide on them: a person may be hidden behind the forgery.
    h.status = ssm::track_list_t::STATUS_FAULT;
    h.status_text = *input_fault_ + (degraded_ ? "; " + h.status_text : "");
    count("frames_input_fault");
  }
  static const std::vector<core::Track> kNoTracks;
  ssm::track_list_t m = to_track_list(h, &frame, input_fault_ ? kNoTracks : pipeline_.tracks());
  m.processing_time_us = timer.elapsed_us();
  last_processing_us_ = static_cast<double>(m.processing_time_us);
  count("frames");
  if (degraded_) count("frames_degraded");
  last_list_us_ = now_us;
  publish_tracks(std::move(m), out);
  const FrameTimer occlusion_timer(measure_processing_time_);
  const core::FrameOutput& fo = pipeline_.process_occlusion(frame);
  if (fo.occlusion_updated) {
    last_occlusion_us_ = static_cast<double>(occlusion_timer.elapsed_us());
    out.occlusion.push_back(to_occlusion_map(frame.stamp_us, name(), pipeline_.static_occlusion(), fo.dynamic_occlusion));
  }
  if (!tracks_sink_ && measure_processing_time_) {
    // Offline the TRACKS are not out yet: their time covers the whole frame.
    out.tracks.back().processing_time_us = timer.elapsed_us();
    last_processing_us_ = static_cast<double>(out.tracks.back().processing_time_us);
  }
}

int8_t TrackerEngine::level(core::TimeUs now_us, std::string& text) const {
  if (input_fault_) {
    text = "FAULT: " + *input_fault_;
    return ssm::health_t::LEVEL_ERROR;
  }
  const core::TimeUs since = std::max(last_usable_us_, first_poll_us_);
  if (first_poll_us_ != 0 && core::us_to_s(now_us - since) > cfg_.assembler.silent_timeout_s) {
    text = "FAULT: no usable scan for " + seconds(core::us_to_s(now_us - since));
    return ssm::health_t::LEVEL_ERROR;
  }
  std::string silent;
  for (std::size_t k = 0; k < cfg_.cell.scanners.size(); ++k)
    if (assembler_.silent(static_cast<int>(k), now_us))
      silent += (silent.empty() ? "" : "; ") + missing_text(static_cast<int>(k), now_us);
  if (!silent.empty()) {
    text = "DEGRADED: " + silent;
    return ssm::health_t::LEVEL_WARN;
  }
  if (degraded_) {
    text = "DEGRADED: " + degraded_text_;
    return ssm::health_t::LEVEL_WARN;
  }
  text = "ok";
  return ssm::health_t::LEVEL_OK;
}

}  // namespace ssm::tracker
