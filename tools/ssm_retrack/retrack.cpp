#include "retrack.hpp"

#include <algorithm>
#include <chrono>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "event_log_sink.hpp"
#include "implementations.hpp"
#include "scan_decode.hpp"
#include "lcm_convert.hpp"
#include "ssm/core/background.hpp"
#include "ssm/core/config.hpp"
#include "ssm/logger/log_reader.hpp"
#include "tracker_engine.hpp"

namespace ssm::tools {

namespace {

// Scanner index by scan channel, -1 for other channels.
int scanner_of(const tracker::TrackerConfig& cfg, std::string_view channel) {
  for (std::size_t i = 0; i < cfg.cell.scanners.size(); ++i)
    if (cfg.scan_channel(cfg.cell.scanners[i].id) == channel) return static_cast<int>(i);
  return -1;
}

// The nearest echo per beam over the first `frames` good scans of every scanner.
core::Background background_from_log(const logger::LogReader& log, const tracker::TrackerConfig& cfg,
                                      int frames, std::string& source) {
  core::BackgroundRecorder rec(cfg.cell);
  std::map<std::string, core::TimeUs> last;
  std::vector<int> used(cfg.cell.scanners.size(), 0);
  core::TimeUs first_us = 0, last_us = 0;
  int skipped = 0;
  for (std::size_t e = 0; e < log.size() && rec.min_frames() < frames; ++e) {
    const auto ev = log.event(e);
    const int i = scanner_of(cfg, ev.channel);
    if (i < 0 || used[i] >= frames) continue;
    ssm::laser_scan_t m;
    if (decode_scan(ev.data, ev.size, m) < 0) {
      ++skipped;
      continue;
    }
    const auto& sc = cfg.cell.scanners[i];
    const core::Scan s = tracker::to_scan(m);
    if (m.scanner_id != sc.id || !core::check_scan(s, sc, cfg.absurd_factor).ok ||
        (last.count(sc.id) && s.stamp_us <= last[sc.id])) {
      ++skipped;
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
    throw std::runtime_error(o.str());
  }
  std::ostringstream o;
  o.precision(3);
  o << "recorded from the log's first " << frames << " scans per scanner ("
    << core::us_to_s(first_us - log.start_utime()) << " s to " << core::us_to_s(last_us - log.start_utime())
    << " s after the log start; " << skipped << " bad scans skipped): assumes the cell was empty then";
  source = o.str();
  return rec.result();
}

}  // namespace

RetrackStats run_retrack(const RetrackOptions& opt, const RetrackProgress& progress) {
  using Clock = std::chrono::steady_clock;
  const auto seconds_since = [](Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
  };
  const auto wall0 = Clock::now();
  RetrackStats st;
  const logger::LogReader log(opt.log);
  // Receive-time jitter is tolerated (the engine's time is the running
  // maximum); a real jump back (logs concatenated out of order) is not.
  {
    const auto& idx = log.index();
    for (std::size_t i = 1; i < idx.size(); ++i) {
      const std::int64_t back = idx[i - 1].utime - idx[i].utime;
      if (back <= 0) continue;
      if (back > kMaxTimeBackstepUs)
        throw std::runtime_error(opt.log.string() + ": event " + std::to_string(i) + " (byte offset " +
                                 std::to_string(idx[i].offset) + ") is " + std::to_string(back) +
                                 " us earlier than the one before; re-tracking needs a time-ordered log");
      ++st.time_backsteps;
      st.max_backstep_us = std::max(st.max_backstep_us, back);
    }
  }
  st.index_s = seconds_since(wall0);
  tracker::TrackerConfig cfg = opt.config;
  cfg.impl = opt.impl;
  cfg.channels.tracks = opt.tracks_channel;
  cfg.channels.occlusion = opt.occlusion_channel;

  const auto bg0 = Clock::now();
  core::Background bg;
  if (!opt.background_file.empty()) {
    bg = tracker::load_matching_background(opt.background_file, cfg.cell);
    st.background_source = "from file " + opt.background_file.string();
  } else {
    bg = background_from_log(log, cfg, opt.background_frames, st.background_source);
    if (!opt.save_background.empty()) core::save_background(bg, opt.save_background);
  }
  const auto impls = tracker::tracker_implementations();
  tracker::TrackerEngine engine(cfg, bg, impls.create(cfg.impl, cfg.pipeline.cluster));
  st.background_s = seconds_since(bg0);

  // What to do with each channel of the log, by channel id (no string work per event).
  enum : int { kCopy = -1, kReplace = -2 };
  std::vector<int> action;
  for (const auto& ch : log.channels())
    action.push_back(ch == cfg.channels.tracks || ch == cfg.channels.occlusion ? kReplace
                                                                                : scanner_of(cfg, ch));

  EventLogSink::Options so;
  so.writer_thread = opt.writer_thread;
  EventLogSink out(opt.out, so);
  tracker::EngineOutput produced;
  auto flush = [&](core::TimeUs t) {
    for (auto& m : produced.tracks) {
      if (opt.zero_processing_time) m.processing_time_us = 0;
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

  st.log_duration_s = log.duration_s();
  const std::size_t n = log.size();
  const auto& index = log.index();
  const auto& channels = log.channels();
  const std::size_t report_every = std::max<std::size_t>(1, n / 50);
  ssm::laser_scan_t msg;
  core::TimeUs now = n > 0 ? index.front().utime : 0;
  for (std::size_t e = 0; e < n; ++e) {
    const auto ev = log.event(e);
    now = std::max(now, ev.utime);
    ++st.events_in;
    // Time passes up to this event first (frames whose wait expired, FAULT lists).
    engine.poll(now, produced);
    if (!produced.tracks.empty() || !produced.occlusion.empty()) flush(now);
    const int act = action[index[e].channel_id];
    if (act == kReplace) {
      ++st.events_replaced;
      continue;
    }
    // In the file (and the map) the payload follows the channel name.
    out.copy(ev.channel, ev.utime, ev.data - ev.channel.size(), ev.size);
    ++st.events_copied;
    if (act >= 0) {
      ++st.scans;
      const auto t0 = Clock::now();
      const bool ok = decode_scan(ev.data, ev.size, msg) >= 0;
      const auto t1 = Clock::now();
      st.decode_s += std::chrono::duration<double>(t1 - t0).count();
      const std::string& ch = channels[index[e].channel_id];
      if (!ok) {
        ++st.scan_decode_errors;
        engine.on_decode_error(ch);
      } else {
        engine.on_scan(msg, ch, now, produced);
        st.track_s += seconds_since(t1);
        flush(now);
      }
    }
    if (progress && e % report_every == 0) progress(static_cast<double>(e) / static_cast<double>(n), st);
  }
  // The last frame may still be waiting for a scanner.
  const core::TimeUs end = now + core::s_to_us(cfg.assembler.max_wait_s);
  engine.poll(end, produced);
  produced.tracks.erase(std::remove_if(produced.tracks.begin(), produced.tracks.end(),
                                       [](const auto& m) { return m.status == ssm::track_list_t::STATUS_FAULT; }),
                        produced.tracks.end());
  flush(end);
  const auto fin0 = Clock::now();
  out.finish();
  st.write_wait_s = out.producer_wait_s() + seconds_since(fin0);
  st.wall_s = seconds_since(wall0);
  st.speed_x = st.wall_s > 0 ? st.log_duration_s / st.wall_s : 0.0;
  if (progress) progress(1.0, st);
  return st;
}

}  // namespace ssm::tools
