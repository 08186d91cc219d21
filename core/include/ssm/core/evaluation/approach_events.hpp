#pragma once
// Approach events of a trial, measured from ground truth (docs/DESIGN.md#trial-report-and-analysis-tools).
//
// An approach event is a stretch of time during which a human is close to the
// robot's TCP. It starts at the first ground-truth sample whose TCP-to-nearest-
// human distance d is below the approach threshold A(t), and ends at the first
// later sample with d > A_start + hysteresis (A_start: A at the start), so that
// a threshold that moves while the robot brakes does not chop one approach into
// several. A(t) is, in order of preference:
//   - a fixed distance when the caller gives one (ssm_report --approach-m);
//   - else the pause threshold S in force (the monitor's decisive separation);
//   - else a fallback distance;
// and never less than the contact threshold C(t), so that every crossing of
// the contact threshold lies inside an event and no failure can be missed.
//
// Per event: the minimum distance, the pause threshold in force, the contact
// threshold, when the stop was issued, the stopping time and distance, the
// speed when d crossed the contact threshold, and whether the robot was at
// rest (|v| <= stopped speed) whenever d was below the contact threshold.
#include <optional>
#include <vector>

#include "ssm/core/base/geometry.hpp"
#include "ssm/core/base/time.hpp"

namespace ssm::core::inline evaluation {

// One ground-truth sample (GROUND_TRUTH).
struct TruthSample {
  TimeUs utime = 0;
  Point2 tcp;
  double tcp_z_m = 0.0;
  double tcp_speed_m_s = 0.0;
  double contact_threshold_m = 0.0;   // C_R + C_H
  std::optional<double> distance_m;   // TCP to nearest human centre; none without humans
  bool contact = false;
};

// The pause threshold the monitor had in force from `utime` on (SSM_STATUS).
struct ThresholdSample {
  TimeUs utime = 0;
  std::optional<double> pause_threshold_m;  // S of the decisive pair; none if no pair
};

enum class CommandOp { resume, slow, stop };

// One monitor command (SSM_COMMAND), heartbeats included.
struct CommandSample {
  TimeUs utime = 0;
  CommandOp op = CommandOp::stop;
};

struct EventParams {
  std::optional<double> approach_threshold_m;  // fixed A; else S in force
  double fallback_approach_m = 2.0;            // A when no S is known
  double hysteresis_m = 0.05;
  double stopped_speed_m_s = 0.01;             // |v| at or below this is "at rest"
};

struct ApproachEvent {
  TimeUs start_us = 0;
  TimeUs end_us = 0;               // last sample of the event
  bool open_at_end = false;        // the log ended inside the event
  double approach_threshold_m = 0.0;
  double min_distance_m = 0.0;
  TimeUs min_distance_us = 0;
  double contact_threshold_m = 0.0;             // at the event's closest approach
  std::optional<double> pause_threshold_m;      // S when the stop was issued, else at start
  std::optional<TimeUs> stop_issued_us;         // onset of the STOP that covered the event
  std::optional<double> stopping_time_s;        // stop issued -> |v| <= stopped speed
  std::optional<double> stopping_distance_m;    // TCP path over that time
  std::optional<TimeUs> contact_threshold_crossed_us;
  std::optional<double> speed_at_contact_threshold_m_s;
  double max_speed_below_contact_m_s = 0.0;
  double time_below_contact_s = 0.0;
  bool contact_flagged = false;    // ground truth reported contact in the event
  bool stopped_before_contact = true;
};

// Pause threshold in force at t: the last sample at or before t (sample and hold);
// none before the first sample. `thresholds` sorted by utime.
std::optional<double> pause_threshold_at(const std::vector<ThresholdSample>& thresholds, TimeUs t);

// Onset of the STOP in force at t: the first STOP after the last non-STOP
// command at or before t; none when the command in force at t is not STOP.
std::optional<TimeUs> stop_onset_at(const std::vector<CommandSample>& commands, TimeUs t);

// First STOP onset (a STOP following a non-STOP, or the first command) in [from, to].
std::optional<TimeUs> first_stop_onset_in(const std::vector<CommandSample>& commands,
                                          TimeUs from, TimeUs to);

// All approach events; every input sorted by utime.
std::vector<ApproachEvent> find_approach_events(const std::vector<TruthSample>& truth,
                                                const std::vector<ThresholdSample>& thresholds,
                                                const std::vector<CommandSample>& commands,
                                                const EventParams& params);

}  // namespace ssm::core::evaluation
