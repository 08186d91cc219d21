#include "track_compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "ssm/common/lcm_decode.hpp"
#include "ssm/common/json_writer.hpp"
#include "ssm/ground_truth_t.hpp"
#include "ssm/logger/log_reader.hpp"
#include "ssm/track_list_t.hpp"

namespace ssm::tools {

namespace {

struct TruthSample {
  core::TimeUs t = 0;
  std::vector<core::MotObject> humans;
};

const core::MotObject* find_id(const std::vector<core::MotObject>& v, int id) {
  for (const auto& o : v)
    if (o.id == id) return &o;
  return nullptr;
}

// Truth at time t, or false when no sample is within max_gap.
bool truth_at(const std::vector<TruthSample>& truth, core::TimeUs t, double max_gap_s,
              std::vector<core::MotObject>& out) {
  out.clear();
  if (truth.empty()) return false;
  const auto it = std::lower_bound(truth.begin(), truth.end(), t,
                                   [](const TruthSample& s, core::TimeUs v) { return s.t < v; });
  const TruthSample* after = it == truth.end() ? nullptr : &*it;
  const TruthSample* before = it == truth.begin() ? nullptr : &*(it - 1);
  const double gap_before = before ? core::us_to_s(t - before->t) : INFINITY;
  const double gap_after = after ? core::us_to_s(after->t - t) : INFINITY;
  if (std::min(gap_before, gap_after) > max_gap_s) return false;
  if (!before || !after || after->t == before->t) {
    out = (gap_before <= gap_after ? before : after)->humans;
    return true;
  }
  const double w = static_cast<double>(t - before->t) / static_cast<double>(after->t - before->t);
  const TruthSample* nearer = w < 0.5 ? before : after;
  for (const auto& h : nearer->humans) {
    const auto* a = find_id(before->humans, h.id);
    const auto* b = find_id(after->humans, h.id);
    if (a && b)
      out.push_back({h.id, {a->p.x_m + w * (b->p.x_m - a->p.x_m), a->p.y_m + w * (b->p.y_m - a->p.y_m)}});
    else
      out.push_back(h);
  }
  return true;
}

std::string fmt(double v, int prec) {
  if (!std::isfinite(v)) return "n/a";
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", prec, v);
  return b;
}

}  // namespace

CompareResult compare_tracks(const std::filesystem::path& path, const CompareOptions& opt) {
  const logger::LogReader log(path);
  CompareResult res;
  std::vector<TruthSample> truth;
  std::map<std::string, std::vector<std::pair<std::int64_t, std::size_t>>> lists;   // channel -> (utime, event)
  for (const auto& ch : opt.tracks_channels) lists[ch];
  for (std::size_t e = 0; e < log.size(); ++e) {
    const auto ev = log.event(e);
    if (ev.channel == opt.truth_channel) {
      ssm::ground_truth_t g;
      if (!common::decode_lcm(g, ev.data, ev.size)) {
        ++res.truth_decode_errors;
        continue;
      }
      TruthSample s;
      s.t = g.utime;
      for (const auto& h : g.humans)
        if (std::isfinite(h.x_m) && std::isfinite(h.y_m)) s.humans.push_back({h.id, {h.x_m, h.y_m}});
      truth.push_back(std::move(s));
      continue;
    }
    const auto it = lists.find(std::string(ev.channel));
    if (it != lists.end()) it->second.push_back({0, e});
  }
  std::stable_sort(truth.begin(), truth.end(), [](const auto& a, const auto& b) { return a.t < b.t; });
  res.truth_samples = static_cast<std::int64_t>(truth.size());

  for (const auto& ch : opt.tracks_channels) {
    ChannelResult cr;
    cr.channel = ch;
    core::MotAccumulator acc(opt.gate_m, opt.lag);
    std::vector<double> proc;
    // Decode, then score in measurement-time order.
    std::vector<ssm::track_list_t> msgs;
    for (const auto& [unused, e] : lists[ch]) {
      const auto ev = log.event(e);
      ssm::track_list_t m;
      if (!common::decode_lcm(m, ev.data, ev.size)) {
        ++cr.decode_errors;
        continue;
      }
      msgs.push_back(std::move(m));
    }
    std::stable_sort(msgs.begin(), msgs.end(), [](const auto& a, const auto& b) { return a.utime < b.utime; });
    core::MotFrame f;
    for (const auto& m : msgs) {
      ++cr.lists;
      cr.tracker_name = m.tracker_name;
      if (m.status == ssm::track_list_t::STATUS_DEGRADED) ++cr.degraded;
      if (m.status == ssm::track_list_t::STATUS_FAULT) ++cr.faults;
      else proc.push_back(static_cast<double>(m.processing_time_us));
      if (!truth_at(truth, m.utime, opt.max_truth_gap_s, f.truth)) {
        ++cr.unscored;
        continue;
      }
      f.stamp_us = m.utime;
      f.hypotheses.clear();
      if (m.status != ssm::track_list_t::STATUS_FAULT)
        for (const auto& t : m.tracks) {
          if (t.state == ssm::track_t::STATE_TENTATIVE && !opt.include_tentative) continue;
          f.hypotheses.push_back({t.id, {t.x_m, t.y_m}});
        }
      if (opt.sector_deg) keep_in_sector(f, opt.sector_deg->first, opt.sector_deg->second);
      acc.add(f);
    }
    cr.mot = acc.result();
    cr.processing_p50_us = core::percentile(proc, 50);
    cr.processing_p99_us = core::percentile(proc, 99);
    cr.processing_max_us = proc.empty() ? 0.0 : *std::max_element(proc.begin(), proc.end());
    res.channels.push_back(std::move(cr));
  }
  return res;
}

void keep_in_sector(core::MotFrame& f, double min_deg, double max_deg) {
  const auto outside = [&](const core::MotObject& o) {
    const double b = std::atan2(o.p.y_m, o.p.x_m) * 180.0 / M_PI;
    return b < min_deg || b > max_deg;
  };
  std::erase_if(f.truth, outside);
  std::erase_if(f.hypotheses, outside);
}

std::string format_table(const CompareResult& r, double gate_m, const core::LagOptions& lag) {
  std::ostringstream o;
  char line[512];
  std::snprintf(line, sizeof line, "%-16s %-6s %7s %7s %8s %7s %5s %6s %7s %7s %9s %9s %5s %8s\n", "channel",
                "impl", "frames", "MOTA", "MOTP_m", "IDF1", "IDSW", "FP", "misses", "truth", "p50_us", "p99_us", "lag",
                "lag_max_s");
  o << "gate " << fmt(gate_m, 2) << " m; lag: farther than " << fmt(lag.distance_m, 2) << " m for more than "
    << fmt(lag.duration_s, 2) << " s; " << r.truth_samples << " truth samples\n"
    << line;
  for (const auto& c : r.channels) {
    std::snprintf(line, sizeof line, "%-16s %-6s %7lld %7s %8s %7s %5lld %6lld %7lld %7lld %9s %9s %5lld %8s\n",
                  c.channel.c_str(), c.tracker_name.c_str(), static_cast<long long>(c.mot.frames),
                  fmt(c.mot.mota, 4).c_str(), fmt(c.mot.motp_m, 4).c_str(), fmt(c.mot.idf1, 4).c_str(),
                  static_cast<long long>(c.mot.id_switches), static_cast<long long>(c.mot.false_positives),
                  static_cast<long long>(c.mot.misses), static_cast<long long>(c.mot.truth_objects),
                  fmt(c.processing_p50_us, 0).c_str(), fmt(c.processing_p99_us, 0).c_str(),
                  static_cast<long long>(c.mot.lag_events), fmt(c.mot.longest_lag_s, 2).c_str());
    o << line;
  }
  for (const auto& c : r.channels)
    for (const auto& p : c.mot.persons)
      o << c.channel << " person " << p.truth_id << ": " << p.frames << " frames followed, distance mean "
        << fmt(p.mean_distance_m, 3) << " m max " << fmt(p.max_distance_m, 3) << " m, " << p.lag_events
        << " lag events, longest lag " << fmt(p.longest_lag_s, 2) << " s\n";
  for (const auto& c : r.channels)
    if (c.lists == 0) o << "note: no track lists on " << c.channel << "\n";
    else if (c.unscored || c.faults || c.degraded || c.decode_errors)
      o << "note: " << c.channel << ": " << c.unscored << " lists without truth nearby (not scored), "
        << c.degraded << " degraded, " << c.faults << " fault, " << c.decode_errors << " undecodable\n";
  return o.str();
}

std::string to_json(const CompareResult& r, const CompareOptions& opt) {
  common::Json channels = common::Json::object();
  for (const auto& c : r.channels) {
    const auto& m = c.mot;
    common::Json persons = common::Json::array();
    for (const auto& p : m.persons)
      persons.push_back({{"truth_id", p.truth_id},
                         {"frames", p.frames},
                         {"mean_distance_m", p.mean_distance_m},
                         {"max_distance_m", p.max_distance_m},
                         {"lag_events", p.lag_events},
                         {"longest_lag_s", p.longest_lag_s}});
    channels[c.channel] = {{"tracker_name", c.tracker_name},
                           {"frames", m.frames},
                           {"mota", m.mota},
                           {"motp_m", m.motp_m},
                           {"idf1", m.idf1},
                           {"id_switches", m.id_switches},
                           {"false_positives", m.false_positives},
                           {"misses", m.misses},
                           {"matches", m.matches},
                           {"truth_objects", m.truth_objects},
                           {"hypotheses", m.hypotheses},
                           {"idtp", m.idtp},
                           {"idfp", m.idfp},
                           {"idfn", m.idfn},
                           {"lists", c.lists},
                           {"unscored", c.unscored},
                           {"degraded", c.degraded},
                           {"faults", c.faults},
                           {"decode_errors", c.decode_errors},
                           {"processing_time_p50_us", c.processing_p50_us},
                           {"processing_time_p99_us", c.processing_p99_us},
                           {"processing_time_max_us", c.processing_max_us},
                           {"lag_events", m.lag_events},
                           {"longest_lag_s", m.longest_lag_s},
                           {"persons", std::move(persons)}};
  }
  const common::Json j = {{"gate_m", opt.gate_m},
                          {"truth_channel", opt.truth_channel},
                          {"truth_samples", r.truth_samples},
                          {"include_tentative", opt.include_tentative},
                          {"sector_deg", opt.sector_deg ? common::Json{opt.sector_deg->first, opt.sector_deg->second}
                                                        : common::Json(nullptr)},
                          {"lag_distance_m", opt.lag.distance_m},
                          {"lag_duration_s", opt.lag.duration_s},
                          {"channels", std::move(channels)}};
  return common::json_text(j, common::JsonLayout::kIndented) + "\n";
}

}  // namespace ssm::tools
