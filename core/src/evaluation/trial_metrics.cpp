#include "ssm/core/evaluation/trial_metrics.hpp"

#include <algorithm>
#include <cmath>

namespace ssm::core::inline evaluation {
namespace {

// The time sample i stands for: until the next sample, capped; 0 for the last.
double sample_dt(const std::vector<TruthSample>& truth, std::size_t i, double max_gap_s) {
  if (i + 1 >= truth.size()) return 0.0;
  return std::min(us_to_s(truth[i + 1].utime - truth[i].utime), max_gap_s);
}

}  // namespace

double robot_travel_m(const std::vector<TruthSample>& truth) {
  double sum = 0.0;
  for (std::size_t i = 1; i < truth.size(); ++i) {
    const double dz = truth[i].tcp_z_m - truth[i - 1].tcp_z_m;
    sum += std::hypot(distance(truth[i].tcp, truth[i - 1].tcp), dz);
  }
  return sum;
}

double time_at_full_speed_s(const std::vector<TruthSample>& truth, double full_speed_m_s,
                            double tolerance, double max_gap_s) {
  if (!(full_speed_m_s > 0.0)) return 0.0;
  const double floor = (1.0 - tolerance) * full_speed_m_s;
  double t = 0.0;
  for (std::size_t i = 0; i < truth.size(); ++i)
    if (truth[i].tcp_speed_m_s >= floor) t += sample_dt(truth, i, max_gap_s);
  return t;
}

double time_at_rest_s(const std::vector<TruthSample>& truth, double stopped_speed_m_s,
                      double max_gap_s) {
  double t = 0.0;
  for (std::size_t i = 0; i < truth.size(); ++i)
    if (truth[i].tcp_speed_m_s <= stopped_speed_m_s) t += sample_dt(truth, i, max_gap_s);
  return t;
}

double observed_full_speed_m_s(const std::vector<TruthSample>& truth) {
  double v = 0.0;
  for (const TruthSample& s : truth)
    if (std::isfinite(s.tcp_speed_m_s)) v = std::max(v, s.tcp_speed_m_s);
  return v;
}

int count_stop_onsets(const std::vector<CommandSample>& commands) {
  int n = 0;
  for (std::size_t i = 0; i < commands.size(); ++i)
    if (commands[i].op == CommandOp::stop && (i == 0 || commands[i - 1].op != CommandOp::stop)) ++n;
  return n;
}

TrialSummary summarize_trial(const std::vector<TruthSample>& truth,
                             const std::vector<CommandSample>& commands,
                             const std::vector<ApproachEvent>& events,
                             std::optional<double> full_speed_m_s, double full_speed_tolerance,
                             double stopped_speed_m_s) {
  TrialSummary s;
  if (!truth.empty()) s.duration_s = us_to_s(truth.back().utime - truth.front().utime);
  s.events = static_cast<int>(events.size());
  s.failures = static_cast<int>(
      std::count_if(events.begin(), events.end(), [](const ApproachEvent& e) { return !e.stopped_before_contact; }));
  s.robot_travel_m = robot_travel_m(truth);
  s.full_speed_m_s = full_speed_m_s.value_or(observed_full_speed_m_s(truth));
  s.time_at_full_speed_s = time_at_full_speed_s(truth, s.full_speed_m_s, full_speed_tolerance);
  s.time_at_rest_s = time_at_rest_s(truth, stopped_speed_m_s);
  bool prev_contact = false;
  for (const TruthSample& t : truth) {
    if (t.distance_m && (!s.min_distance_m || *t.distance_m < *s.min_distance_m))
      s.min_distance_m = t.distance_m;
    if (t.contact && !prev_contact) ++s.contacts;
    prev_contact = t.contact;
  }
  s.stops_issued = count_stop_onsets(commands);
  return s;
}

}  // namespace ssm::core::evaluation
