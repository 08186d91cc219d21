#include "retrack.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <spdlog/spdlog.h>

#include "implementations.hpp"
#include "lcm_convert.hpp"
#include "scan_decode.hpp"
#include "ssm/base_pose_t.hpp"
#include "ssm/common/cpu_clock.hpp"
#include "ssm/core/base/config.hpp"
#include "ssm/core/tracking/background.hpp"
#include "ssm/core/tracking/ego_motion.hpp"
#include "ssm/logger/log_reader.hpp"
#include "ssm/logger/log_writer.hpp"
#include "tracker_engine.hpp"

namespace ssm::tools {

namespace {

double cpu_s(std::int64_t cpu_us) { return 1e-6 * static_cast<double>(cpu_us); }

// Scanner index by scan channel, -1 for other channels.
int scanner_of(const tracker::TrackerConfig& cfg, std::string_view channel) {
  for (std::size_t i = 0; i < cfg.cell.scanners.size(); ++i)
    if (cfg.scan_channel(cfg.cell.scanners[i].id) == channel) return static_cast<int>(i);
  return -1;
}

// The nearest echo per beam over the first `frames` good scans of every scanner.
core::Background background_from_log(const std::filesystem::path& file, const tracker::TrackerConfig& cfg,
                                      int frames, std::string& source) {
  logger::LogStream log(file);
  core::BackgroundRecorder rec(cfg.cell);
  std::map<std::string, core::TimeUs> last;
  std::vector<int> used(cfg.cell.scanners.size(), 0), refused(cfg.cell.scanners.size(), 0);
  std::vector<std::string> first_refusal(cfg.cell.scanners.size());  // why, for the error
  core::TimeUs start_us = 0, first_us = 0, last_us = 0;
  int skipped = 0;
  std::vector<int> scanner;   // by channel id
  logger::EventView ev;
  while (rec.min_frames() < frames && log.next(ev)) {
    if (log.events() == 1) start_us = ev.utime;
    if (ev.channel_id >= scanner.size()) scanner.push_back(scanner_of(cfg, ev.channel));
    const int i = scanner[ev.channel_id];
    if (i < 0 || used[i] >= frames) continue;
    ssm::laser_scan_t m;
    if (decode_scan(ev.data, ev.size, m) < 0) {
      ++skipped;
      continue;
    }
    const auto& sc = cfg.cell.scanners[i];
    const core::Scan s = tracker::to_scan(m);
    std::string why;
    if (m.scanner_id != sc.id) why = "scanner_id '" + m.scanner_id + "'";
    else if (const auto c = core::check_scan(s, sc, cfg.absurd_factor); !c.ok) why = c.reason;
    else if (last.count(sc.id) && s.stamp_us <= last[sc.id]) why = "repeated or out-of-order stamp";
    if (!why.empty()) {
      ++skipped;
      ++refused[i];
      if (first_refusal[i].empty()) first_refusal[i] = std::move(why);
      continue;
    }
    last[sc.id] = s.stamp_us;
    rec.add(s);
    ++used[i];
    if (first_us == 0) first_us = ev.utime;
    last_us = ev.utime;
  }
  if (rec.min_frames() < frames) {
    std::ostringstream o;
    o << "cannot record a background from the log: need " << frames << " good scans per scanner, got";
    for (const auto& s : cfg.cell.scanners) o << " " << s.id << "=" << rec.frames(s.id);
    // The first refusal says what to fix (e.g. the cell's angles against the recording's).
    for (std::size_t i = 0; i < cfg.cell.scanners.size(); ++i)
      if (refused[i] > 0)
        o << "; " << cfg.cell.scanners[i].id << ": " << refused[i] << " scans refused, the first: " << first_refusal[i];
    throw std::runtime_error(o.str());
  }
  std::ostringstream o;
  o.precision(3);
  o << "recorded from the log's first " << frames << " scans per scanner ("
    << core::us_to_s(first_us - start_us) << " s to " << core::us_to_s(last_us - start_us)
    << " s after the log start; " << skipped << " bad scans skipped): assumes the cell was empty then";
  source = o.str();
  return rec.result();
}

// Every BASE_POSE of the log (undecodable, NaN and out-of-order ones left
// out, as add_base_pose counts them): the engine's pose history.
core::PoseHistory read_base_poses(const std::filesystem::path& file, const std::string& channel) {
  logger::LogStream log(file);
  core::PoseHistory poses;
  logger::EventView ev;
  std::vector<int> is_pose;   // by channel id
  while (log.next(ev)) {
    if (ev.channel_id >= is_pose.size()) is_pose.push_back(log.channels()[ev.channel_id] == channel);
    if (!is_pose[ev.channel_id]) continue;
    ssm::base_pose_t m;
    if (m.decode(ev.data, 0, static_cast<int>(ev.size)) != static_cast<int>(ev.size)) continue;
    poses.add(m.utime, core::Pose2{m.x_m, m.y_m, m.yaw_rad});
  }
  return poses;
}

#ifdef SSM_RETRACK_SCAN_ODOMETRY
// The base's poses estimated from the cell's first scanner (scan to scan):
// the laser's pose in the odometry frame, moved onto the base through the
// laser's mount (the scanner's pose in the cell, the cell's on the base).
core::PoseHistory scan_odometry_poses(const RetrackOptions& opt, const tracker::TrackerConfig& cfg,
                                      RetrackStats& st) {
  if (cfg.cell.scanners.empty()) throw std::runtime_error("scan odometry: the cell has no scanner");
  const auto& sc = cfg.cell.scanners.front();
  st.scan_odometry_scanner = sc.id;
  const core::Pose2 laser_on_base = core::compose(opt.cell_on_base, sc.pose);
  const core::Pose2 base_in_laser = core::inverse(laser_on_base);
  core::ScanOdometry odo(opt.scan_odometry_params);
  core::PoseHistory poses;
  logger::LogStream log(opt.log);
  logger::EventView ev;
  std::vector<int> scanner;   // by channel id
  ssm::laser_scan_t m;
  std::optional<core::Pose2> prev;
  while (log.next(ev)) {
    if (ev.channel_id >= scanner.size()) scanner.push_back(scanner_of(cfg, ev.channel));
    if (scanner[ev.channel_id] != 0 || decode_scan(ev.data, ev.size, m) < 0 || m.scanner_id != sc.id) continue;
    const core::Scan scan = tracker::to_scan(m);
    if (!core::check_scan(scan, sc, cfg.absurd_factor).ok) continue;   // the engine refuses it too
    const auto points = core::scan_points_laser(scan, sc);
    const auto step = odo.add(scan.stamp_us, points);
    if (step.kind == core::ScanOdometryStep::Kind::kNotIncreasing) continue;
    if (step.kind != core::ScanOdometryStep::Kind::kMatched)
      spdlog::debug("scan odometry: scan {} at {} ({} points): not matched ({}), pose {:.3f} {:.3f} {:.4f}",
                    m.seq, scan.stamp_us, points.size(), step.problem, step.pose.x_m, step.pose.y_m, step.pose.yaw_rad);
    else
      spdlog::trace("scan odometry: scan {} at {} ({} points): pose {:.3f} {:.3f} {:.4f}{}", m.seq, scan.stamp_us,
                    points.size(),
                    step.pose.x_m, step.pose.y_m, step.pose.yaw_rad, step.new_keyframe ? " (keyframe)" : "");
    if (prev) {
      const core::Pose2 d = core::relative_motion(*prev, step.pose);
      st.scan_odometry_path_m += std::hypot(d.x_m, d.y_m);
      st.scan_odometry_turn_rad += d.yaw_rad;
    }
    prev = step.pose;
    poses.add(scan.stamp_us, core::compose(step.pose, base_in_laser));
  }
  st.scan_odometry = odo.counts();
  return poses;
}
#endif

// The base's motion for the summary.
void add_base_pose(const logger::EventView& ev, core::PoseHistory& poses, RetrackStats& st) {
  ssm::base_pose_t m;
  if (m.decode(ev.data, 0, static_cast<int>(ev.size)) != static_cast<int>(ev.size)) {
    ++st.base_pose_errors;
    return;
  }
  const core::Pose2 p{m.x_m, m.y_m, m.yaw_rad};
  const bool first = poses.empty();
  const auto prev = first ? std::optional<core::Pose2>{} : poses.at(poses.last_us());
  if (poses.add(m.utime, p) != core::PoseHistory::Added::kAdded) {
    ++st.base_pose_errors;   // NaN, or not after the one before (another scanner's stamp order)
    return;
  }
  ++st.base_poses;
  if (prev) {
    const core::Pose2 d = core::relative_motion(*prev, p);
    st.base_path_m += std::hypot(d.x_m, d.y_m);
    st.base_turn_rad += d.yaw_rad;
  }
  poses.drop_before(m.utime);
}

}  // namespace

bool scan_odometry_available() {
#ifdef SSM_RETRACK_SCAN_ODOMETRY
  return true;
#else
  return false;
#endif
}

RetrackStats run_retrack(const RetrackOptions& opt, const RetrackProgress& progress) {
  using Clock = std::chrono::steady_clock;
  const auto seconds_since = [](Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
  };
  const auto wall0 = Clock::now();
  const double main0 = cpu_s(common::thread_cpu_us());
  RetrackStats st;
  tracker::TrackerConfig cfg = opt.config;
  cfg.impl = opt.impl;
  cfg.channels.tracks = opt.tracks_channel;
  cfg.channels.occlusion = opt.occlusion_channel;

  // Declared before the writer: the writer borrows the events it copies from
  // the stream's chunks until it has written them.
  logger::LogStream log(opt.log);
  const auto bg0 = Clock::now();
  core::Background bg;
  cfg.pipeline.cell_on_base = opt.cell_on_base;
  if (opt.background_file == core::kNoBackground) {
    bg = core::no_background(cfg.cell);
    st.background_source = "none (every echo inside the protected area is foreground)";
  } else if (opt.background_file == core::kOnlineBackground) {
    bg = tracker::background_for(cfg, opt.background_file);
    st.background_source = "online (a static map learned while tracking; every other echo inside the protected "
                           "area is foreground)";
  } else if (!opt.background_file.empty()) {
    bg = tracker::load_matching_background(opt.background_file, cfg.cell);
    st.background_source = "from file " + opt.background_file.string();
  } else {
    bg = background_from_log(opt.log, cfg, opt.background_frames, st.background_source);
    if (!opt.save_background.empty()) core::save_background(bg, opt.save_background);
  }
  const auto impls = tracker::tracker_implementations();
  tracker::TrackerEngine engine(cfg, bg, impls.create(cfg.impl, cfg.pipeline.cluster));
  engine.set_measure_processing_time(!opt.zero_processing_time);
  if (opt.ego_motion && opt.scan_odometry) {
#ifdef SSM_RETRACK_SCAN_ODOMETRY
    core::PoseHistory poses = scan_odometry_poses(opt, cfg, st);
    if (!poses.empty()) engine.set_base_poses(std::move(poses));
#else
    throw std::runtime_error("ego-motion from the scans needs PCL, which this build has not");
#endif
  } else if (opt.ego_motion && !opt.base_pose_channel.empty()) {
    core::PoseHistory poses = read_base_poses(opt.log, opt.base_pose_channel);
    if (!poses.empty()) engine.set_base_poses(std::move(poses));
  }
  st.background_s = seconds_since(bg0);

  // Written chunk by chunk (the stream's release hook), while the chunk is
  // still in the cache: the buffer never fills first.
  logger::LogWriter::Options wo;
  wo.buffer_bytes = std::size_t{1} << 20;
  logger::LogWriter out(opt.out, wo);
  try {
    const auto write_out = [&] {
      const auto t0 = Clock::now();
      out.flush();
      st.write_s += seconds_since(t0);
    };
    log.on_chunk_release(write_out);
    tracker::EngineOutput produced;
    auto flush = [&](core::TimeUs t) {
      for (auto& m : produced.tracks) {
        out.write_message(cfg.channels.tracks, t, m);
        ++st.track_lists;
        if (m.status == ssm::track_list_t::STATUS_DEGRADED) ++st.degraded;
        if (m.status == ssm::track_list_t::STATUS_FAULT) ++st.faults;
      }
      for (const auto& m : produced.occlusion) {
        out.write_message(cfg.channels.occlusion, t, m);
        ++st.occlusion_maps;
      }
      produced.clear();
    };

    // What to do with each channel, by channel id (no string work per event).
    enum : int { kCopy = -1, kReplace = -2, kBasePose = -3 };
    std::vector<int> action;
    const double file_bytes = std::max<double>(1.0, static_cast<double>(log.file_bytes()));
    ssm::laser_scan_t msg;
    core::PoseHistory poses;
    logger::EventView ev;
    core::TimeUs first = 0;
    ReceiveClock clock;
    while (log.next(ev)) {
      if (st.events_in == 0) first = ev.utime;
      ++st.events_in;
      // Receive-time jitter is tolerated; a real jump back (logs concatenated
      // out of order) is not.
      if (!clock.advance(ev.utime))
        throw std::runtime_error(opt.log.string() + ": event " + std::to_string(st.events_in - 1) +
                                 " (byte offset " + std::to_string(ev.offset) + ") is " +
                                 std::to_string(clock.refused_backstep_us()) +
                                 " us earlier than the one before; re-tracking needs a time-ordered log");
      const core::TimeUs now = clock.now_utime();
      st.time_backsteps = clock.backsteps();
      st.max_backstep_us = clock.max_backstep_us();
      if (ev.channel_id >= action.size()) {
        const std::string& ch = log.channels()[ev.channel_id];
        action.push_back(ch == cfg.channels.tracks || ch == cfg.channels.occlusion ? kReplace
                         : !opt.base_pose_channel.empty() && ch == opt.base_pose_channel ? kBasePose
                                                                                          : scanner_of(cfg, ch));
      }
      // Time passes up to this event first (frames whose wait expired, FAULT lists).
      engine.poll(now, produced);
      if (!produced.tracks.empty() || !produced.occlusion.empty()) flush(now);
      const int act = action[ev.channel_id];
      if (act == kReplace) {
        ++st.events_replaced;
        continue;
      }
      out.write_borrowed(ev.channel, ev.utime, ev.data, ev.size);
      ++st.events_copied;
      if (act == kBasePose) add_base_pose(ev, poses, st);
      if (act >= 0) {
        ++st.scans;
        const auto t0 = Clock::now();
        const bool ok = decode_scan(ev.data, ev.size, msg) >= 0;
        const auto t1 = Clock::now();
        st.decode_s += std::chrono::duration<double>(t1 - t0).count();
        const std::string& ch = log.channels()[ev.channel_id];
        if (!ok) {
          ++st.scan_decode_errors;
          engine.on_decode_error(ch);
        } else {
          engine.on_scan(msg, ch, now, produced);
          st.track_s += seconds_since(t1);
          flush(now);
        }
      }
      if (progress && st.events_in % 1000 == 0) progress(static_cast<double>(log.next_offset()) / file_bytes, st);
    }
    st.log_duration_s = core::us_to_s(clock.last_us() - first);
    st.input_tail_bytes = log.truncated_tail_bytes();
    // Time passes to the end: a silent scanner's FAULT lists (dropped below).
    const core::TimeUs end = clock.now_utime() + core::s_to_us(cfg.assembler.max_wait_s);
    engine.poll(end, produced);
    produced.tracks.erase(std::remove_if(produced.tracks.begin(), produced.tracks.end(),
                                         [](const auto& m) { return m.status == ssm::track_list_t::STATUS_FAULT; }),
                          produced.tracks.end());
    flush(end);
    const auto fin0 = Clock::now();
    out.close();
    st.write_s += seconds_since(fin0);
  } catch (...) {
    // A half-written output is no re-tracked log: it goes (the writer created it).
    std::error_code ec;
    std::filesystem::remove(opt.out, ec);
    throw;
  }
  const auto counter = [&](const char* name) {
    const auto it = engine.counters().find(name);
    return it == engine.counters().end() ? std::int64_t{0} : static_cast<std::int64_t>(it->second);
  };
  st.frames_ego_motion = counter("frames_ego_motion");
  st.frames_without_base_pose = counter("frames_without_base_pose");
  st.static_points = counter("foreground_points_static");
  st.legs_below_probability = counter("legs_below_probability");
  st.legs_sure = counter("legs_sure");
  st.wall_s = seconds_since(wall0);
  st.other_s = st.wall_s - st.background_s - st.decode_s - st.track_s - st.write_s;
  st.main_cpu_s = cpu_s(common::thread_cpu_us()) - main0;
  st.speed_cpu_x = st.main_cpu_s > 0 ? st.log_duration_s / st.main_cpu_s : 0.0;
  st.speed_x = st.wall_s > 0 ? st.log_duration_s / st.wall_s : 0.0;
  if (progress) progress(1.0, st);
  return st;
}

}  // namespace ssm::tools
