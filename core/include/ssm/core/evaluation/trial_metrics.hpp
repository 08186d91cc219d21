#pragma once
// Productivity and overall figures of a trial, from ground truth (docs/DESIGN.md#trial-report-and-analysis-tools):
// how far the TCP travelled, how long it ran at full speed, how close anyone came.
#include <optional>
#include <vector>

#include "ssm/core/evaluation/approach_events.hpp"

namespace ssm::core::inline evaluation {

struct TrialSummary {
  double duration_s = 0.0;
  int events = 0;
  int failures = 0;
  double robot_travel_m = 0.0;
  double time_at_full_speed_s = 0.0;
  double full_speed_m_s = 0.0;          // the speed counted as "full"
  double time_at_rest_s = 0.0;
  std::optional<double> min_distance_m; // over the whole trial; none without humans
  int contacts = 0;                     // rising edges of the ground-truth contact flag
  int stops_issued = 0;                 // STOP onsets in the command stream
};

// Length of the TCP's path (x, y, z), summed over consecutive samples.
double robot_travel_m(const std::vector<TruthSample>& truth);

// Each sample stands for the time until the next one, capped at max_gap_s so
// that a hole in the log does not count as motion (or rest).
// Time with |v| >= (1 - tolerance) * full_speed_m_s.
double time_at_full_speed_s(const std::vector<TruthSample>& truth, double full_speed_m_s,
                            double tolerance = 0.05, double max_gap_s = 0.1);

// Time with |v| <= stopped_speed_m_s.
double time_at_rest_s(const std::vector<TruthSample>& truth, double stopped_speed_m_s,
                      double max_gap_s = 0.1);

// The highest TCP speed in the trial: the programmed speed of a shuttle that
// ran unobstructed at least once. 0 for an empty trial.
double observed_full_speed_m_s(const std::vector<TruthSample>& truth);

int count_stop_onsets(const std::vector<CommandSample>& commands);

// full_speed_m_s: the speed counted as full; none = observed_full_speed_m_s.
TrialSummary summarize_trial(const std::vector<TruthSample>& truth,
                             const std::vector<CommandSample>& commands,
                             const std::vector<ApproachEvent>& events,
                             std::optional<double> full_speed_m_s,
                             double full_speed_tolerance = 0.05,
                             double stopped_speed_m_s = 0.01);

}  // namespace ssm::core::evaluation
