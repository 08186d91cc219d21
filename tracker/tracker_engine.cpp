#include "tracker_engine.hpp"

#include <spdlog/spdlog.h>

#include "frame_timer.hpp"
#include "lcm_convert.hpp"

namespace ssm::tracker {

namespace {

std::vector<std::string> ids_of(const core::CellConfig& cell) {
  std::vector<std::string> ids;
  for (const auto& s : cell.scanners) ids.push_back(s.id);
  return ids;
}

}  // namespace

TrackerEngine::TrackerEngine(const TrackerConfig& cfg, const core::Background& background,
                             std::unique_ptr<core::Clusterer> clusterer)
    : cfg_(cfg),
      pipeline_(cfg.cell, background, cfg.pipeline, std::move(clusterer)),
      assembler_(ids_of(cfg.cell), cfg.assembler),
      status_(ids_of(cfg.cell), {cfg.assembler.silent_timeout_s, cfg.fault_period_s}),
      views_(cfg.cell.scanners.size()) {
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
  if (log_limit_.allow(channel, now_us_))
    spdlog::warn("{}: message does not decode as laser_scan_t", channel);
}

void TrackerEngine::on_scan(const ssm::laser_scan_t& msg, const std::string& channel,
                            core::TimeUs arrival_us, EngineOutput& out, std::optional<core::TimeUs> local_utime) {
  status_.saw(arrival_us);
  now_us_ = arrival_us;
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
      status_.scan(static_cast<std::size_t>(i), arrival_us);
    } else {
      reason = std::string(core::to_string(r)) + " " + std::to_string(msg.utime);
      kind = r == core::AddResult::duplicate ? "duplicate" : "out_of_order";
    }
  }
  if (!reason.empty()) {
    count("scans_rejected");
    count("scans_rejected_" + sc.id);
    count("scans_" + kind + "_" + sc.id);
    // A scanner that sent a bad scan is missing until its next good one; its
    // older scan does not stand in for it (duplicates and late scans leave it).
    if (kind == "bad") assembler_.invalidate(i);
    if (log_limit_.allow(sc.id, arrival_us))
      spdlog::warn("{}: scan seq {} rejected ({} so far): {}", channel, msg.seq, counters_["scans_rejected_" + sc.id],
                   reason);
    status_.scan(static_cast<std::size_t>(i), arrival_us, std::move(reason));
  }
  for (const auto& f : ready_) process(f, arrival_us, out);
  ready_.clear();
}

void TrackerEngine::poll(core::TimeUs now_us, core::TimeUs now_utime, EngineOutput& out) {
  status_.saw(now_us);
  now_us_ = now_us;
  assembler_.poll(now_us, ready_);
  for (const auto& f : ready_) process(f, now_us, out);
  ready_.clear();
  if (auto fault = status_.fault_list(views(now_us), now_us)) {
    count("fault_lists");
    out.tracks.push_back(to_track_list({now_utime, name(), seq_++, std::move(*fault)}, nullptr, {}));
  }
}

void TrackerEngine::publish_tracks(ssm::track_list_t&& m, EngineOutput& out) {
  if (tracks_sink_) {
    tracks_sink_(m);   // published now; the frame's occlusion follows it
  } else {
    out.tracks.push_back(std::move(m));
  }
}

std::span<const core::ScannerLiveness> TrackerEngine::views(core::TimeUs now_us, const core::Frame* frame) const {
  for (std::size_t k = 0; k < views_.size(); ++k) {
    const int i = static_cast<int>(k);
    views_[k] = {frame && frame->covers(k), assembler_.silent(i, now_us), assembler_.age_s(i, now_us)};
  }
  return views_;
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
  std::optional<core::Pose2> base_pose;
  if (poses_) {
    base_pose = poses_->at(frame.stamp_us);
    count(base_pose ? "frames_ego_motion" : "frames_without_base_pose");
  }
  const core::FrameOutput& fo_tracks = pipeline_.process_tracks(frame, base_pose);
  if (pipeline_.static_map()) count("foreground_points_static", fo_tracks.static_points);
  if (cfg_.pipeline.legs.classifier) {
    count("legs_below_probability", fo_tracks.legs_below_probability);
    count("legs_sure", fo_tracks.legs_sure);
  }

  core::StatusVerdict status = status_.frame(views(now_us, &frame), now_us);
  const bool fault = status.status == core::TrackListStatus::kFault;   // an input fault: no tracks
  if (fault) count("frames_input_fault");
  static const std::vector<core::Track> kNoTracks;
  ssm::track_list_t m =
      to_track_list({frame.stamp_us, name(), seq_++, std::move(status)}, &frame, fault ? kNoTracks : pipeline_.tracks());
  m.processing_time_us = timer.elapsed_us();
  last_processing_us_ = static_cast<double>(m.processing_time_us);
  count("frames");
  if (status_.degraded()) count("frames_degraded");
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
  core::StatusVerdict v = status_.health(views(now_us), now_us);
  text = std::move(v.text);
  return to_health_level(v.status);
}

}  // namespace ssm::tracker
