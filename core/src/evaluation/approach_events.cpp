#include "ssm/core/evaluation/approach_events.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ssm::core::inline evaluation {
namespace {

// Samples stand for the time until the next one, up to this (a hole in the log is not time).
constexpr double kMaxSampleGapS = 0.1;

double path_length(const TruthSample& a, const TruthSample& b) {
  const double dz = b.tcp_z_m - a.tcp_z_m;
  return std::hypot(distance(a.tcp, b.tcp), dz);
}

// Index of the last element with utime <= t, or -1.
template <class T>
long last_at_or_before(const std::vector<T>& v, TimeUs t) {
  auto it = std::upper_bound(v.begin(), v.end(), t,
                             [](TimeUs value, const T& s) { return value < s.utime; });
  return static_cast<long>(it - v.begin()) - 1;
}

bool is_stop_onset(const std::vector<CommandSample>& c, std::size_t i) {
  return c[i].op == CommandOp::stop && (i == 0 || c[i - 1].op != CommandOp::stop);
}

}  // namespace

std::optional<double> pause_threshold_at(const std::vector<ThresholdSample>& thresholds, TimeUs t) {
  const long i = last_at_or_before(thresholds, t);
  if (i < 0) return std::nullopt;
  return thresholds[static_cast<std::size_t>(i)].pause_threshold_m;
}

std::optional<TimeUs> stop_onset_at(const std::vector<CommandSample>& commands, TimeUs t) {
  long i = last_at_or_before(commands, t);
  if (i < 0 || commands[static_cast<std::size_t>(i)].op != CommandOp::stop) return std::nullopt;
  while (i > 0 && commands[static_cast<std::size_t>(i - 1)].op == CommandOp::stop) --i;
  return commands[static_cast<std::size_t>(i)].utime;
}

std::optional<TimeUs> first_stop_onset_in(const std::vector<CommandSample>& commands, TimeUs from,
                                          TimeUs to) {
  for (std::size_t i = 0; i < commands.size(); ++i) {
    if (commands[i].utime < from) continue;
    if (commands[i].utime > to) break;
    if (is_stop_onset(commands, i)) return commands[i].utime;
  }
  return std::nullopt;
}

namespace {

double approach_threshold(const TruthSample& s, const std::vector<ThresholdSample>& thresholds,
                          const EventParams& p) {
  double a = p.fallback_approach_m;
  if (p.approach_threshold_m) {
    a = *p.approach_threshold_m;
  } else if (auto sep = pause_threshold_at(thresholds, s.utime); sep && std::isfinite(*sep)) {
    a = *sep;
  }
  return std::max(a, s.contact_threshold_m);
}

// Fills in the stop and its consequences once the event's span is known.
void measure_stop(ApproachEvent& e, const std::vector<TruthSample>& truth,
                  const std::vector<ThresholdSample>& thresholds,
                  const std::vector<CommandSample>& commands, const EventParams& p) {
  e.stop_issued_us = stop_onset_at(commands, e.start_us);
  if (!e.stop_issued_us) e.stop_issued_us = first_stop_onset_in(commands, e.start_us, e.end_us);
  e.pause_threshold_m = pause_threshold_at(thresholds, e.stop_issued_us.value_or(e.start_us));
  if (!e.stop_issued_us) return;

  const TimeUs t0 = *e.stop_issued_us;
  long k = last_at_or_before(truth, t0);
  if (k < 0) k = 0;
  double travelled = 0.0;
  for (auto i = static_cast<std::size_t>(k); i < truth.size(); ++i) {
    if (i > static_cast<std::size_t>(k)) travelled += path_length(truth[i - 1], truth[i]);
    if (truth[i].utime >= t0 && truth[i].tcp_speed_m_s <= p.stopped_speed_m_s) {
      e.stopping_time_s = us_to_s(truth[i].utime - t0);
      e.stopping_distance_m = travelled;
      return;
    }
  }
}

}  // namespace

std::vector<ApproachEvent> find_approach_events(const std::vector<TruthSample>& truth,
                                                const std::vector<ThresholdSample>& thresholds,
                                                const std::vector<CommandSample>& commands,
                                                const EventParams& params) {
  std::vector<ApproachEvent> events;
  std::optional<ApproachEvent> cur;
  constexpr double inf = std::numeric_limits<double>::infinity();

  for (std::size_t i = 0; i < truth.size(); ++i) {
    const TruthSample& s = truth[i];
    const double d = s.distance_m.value_or(inf);

    if (cur && d > cur->approach_threshold_m + params.hysteresis_m) {
      cur->end_us = truth[i - 1].utime;
      events.push_back(*cur);
      cur.reset();
    }
    if (!cur) {
      const double a = approach_threshold(s, thresholds, params);
      if (!(d < a)) continue;
      cur = ApproachEvent{};
      cur->start_us = s.utime;
      cur->approach_threshold_m = a;
      cur->min_distance_m = d;
      cur->min_distance_us = s.utime;
      cur->contact_threshold_m = s.contact_threshold_m;
    }

    ApproachEvent& e = *cur;
    e.end_us = s.utime;
    if (d < e.min_distance_m) {
      e.min_distance_m = d;
      e.min_distance_us = s.utime;
      e.contact_threshold_m = s.contact_threshold_m;
    }
    e.contact_flagged = e.contact_flagged || s.contact;
    if (d < s.contact_threshold_m) {
      if (!e.contact_threshold_crossed_us) {
        e.contact_threshold_crossed_us = s.utime;
        e.speed_at_contact_threshold_m_s = s.tcp_speed_m_s;
      }
      const double dt = i + 1 < truth.size()
                            ? std::min(us_to_s(truth[i + 1].utime - s.utime), kMaxSampleGapS)
                            : 0.0;
      e.time_below_contact_s += dt;
      e.max_speed_below_contact_m_s = std::max(e.max_speed_below_contact_m_s, s.tcp_speed_m_s);
      if (s.tcp_speed_m_s > params.stopped_speed_m_s) e.stopped_before_contact = false;
    }
  }
  if (cur) {
    cur->open_at_end = true;
    events.push_back(*cur);
  }
  for (ApproachEvent& e : events) measure_stop(e, truth, thresholds, commands, params);
  return events;
}

}  // namespace ssm::core::evaluation
