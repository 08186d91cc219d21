#include "retrack.hpp"

#include <algorithm>
#include <chrono>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "implementations.hpp"
#include "lcm_convert.hpp"
#include "ssm/core/background.hpp"
#include "ssm/core/config.hpp"
#include "ssm/logger/log_reader.hpp"
#include "ssm/logger/log_writer.hpp"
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
    if (m.decode(ev.data, 0, static_cast<int>(ev.size)) < 0) {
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
  const auto wall0 = std::chrono::steady_clock::now();
  RetrackStats st;
  const logger::LogReader log(opt.log);
  if (!log.monotonic())
    throw std::runtime_error(opt.log.string() + ": event times go backwards; re-tracking needs a time-ordered log");
  tracker::TrackerConfig cfg = opt.config;
  cfg.impl = opt.impl;
  cfg.channels.tracks = opt.tracks_channel;
  cfg.channels.occlusion = opt.occlusion_channel;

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

  logger::LogWriter out(opt.out);
  std::vector<uint8_t> buf;
  auto write_msg = [&](const std::string& ch, core::TimeUs t, const auto& m) {
    buf.resize(static_cast<std::size_t>(m.getEncodedSize()));
    m.encode(buf.data(), 0, static_cast<int>(buf.size()));
    out.write(ch, t, buf.data(), buf.size());
  };
  tracker::EngineOutput produced;
  auto flush = [&](core::TimeUs t) {
    for (const auto& m : produced.tracks) {
      write_msg(cfg.channels.tracks, t, m);
      ++st.track_lists;
      if (m.status == ssm::track_list_t::STATUS_DEGRADED) ++st.degraded;
      if (m.status == ssm::track_list_t::STATUS_FAULT) ++st.faults;
    }
    for (const auto& m : produced.occlusion) {
      write_msg(cfg.channels.occlusion, t, m);
      ++st.occlusion_maps;
    }
    produced.clear();
  };

  st.log_duration_s = log.duration_s();
  const std::size_t n = log.size();
  const std::size_t report_every = std::max<std::size_t>(1, n / 50);
  ssm::laser_scan_t msg;
  for (std::size_t e = 0; e < n; ++e) {
    const auto ev = log.event(e);
    ++st.events_in;
    // Time passes up to this event first (frames whose wait expired, FAULT lists).
    engine.poll(ev.utime, produced);
    flush(ev.utime);
    if (ev.channel == cfg.channels.tracks || ev.channel == cfg.channels.occlusion) {
      ++st.events_replaced;
      continue;
    }
    out.write(std::string(ev.channel), ev.utime, ev.data, ev.size);
    ++st.events_copied;
    if (scanner_of(cfg, ev.channel) >= 0) {
      ++st.scans;
      if (msg.decode(ev.data, 0, static_cast<int>(ev.size)) < 0) {
        ++st.scan_decode_errors;
        engine.on_decode_error(std::string(ev.channel));
      } else {
        engine.on_scan(msg, std::string(ev.channel), ev.utime, produced);
        flush(ev.utime);
      }
    }
    if (progress && e % report_every == 0) progress(static_cast<double>(e) / static_cast<double>(n), st);
  }
  // The last frame may still be waiting for a scanner.
  const core::TimeUs end = log.end_utime() + core::s_to_us(cfg.assembler.max_wait_s);
  engine.poll(end, produced);
  produced.tracks.erase(std::remove_if(produced.tracks.begin(), produced.tracks.end(),
                                       [](const auto& m) { return m.status == ssm::track_list_t::STATUS_FAULT; }),
                        produced.tracks.end());
  flush(end);
  out.flush();
  st.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  st.speed_x = st.wall_s > 0 ? st.log_duration_s / st.wall_s : 0.0;
  if (progress) progress(1.0, st);
  return st;
}

}  // namespace ssm::tools
