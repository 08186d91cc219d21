#pragma once
// Reaction time, deceleration and detection time from stop positions
// (docs/DESIGN.md#timing-regression). A stop is triggered at the same path point at speeds v_i = i V_100:
//   beam (fast sensor) stops:  P_i = c0 - c1 i - c2 i^2,  t_r = c1 / V_100,  a = V_100^2 / (2 c2)
//   sensor-minus-beam stop difference along the travel: e0 + t_d v  (slope t_d)
// Units: speeds mm/s, positions mm, as in the CSV (header speed,beam_stop,sensor_stop;
// an empty cell means no run). The travel direction is taken from the fit, so the
// sign convention of positions does not matter. One-sided intervals at confidence C
// with k the Student t quantile (dof = n - p): CI = f(c + k se) - f(c), toward
// the larger t_r and t_d and the smaller a (so a_ci <= 0). t_r and a come from
// the beam runs alone; a negative t_d slope (differences that do not grow with
// speed) leaves them valid and marks t_d not identifiable instead of failing.
#include <optional>
#include <string>
#include <vector>

namespace ssm::core::inline evaluation {

struct StopRun {
  double speed_mm_s = 0.0;
  std::optional<double> beam_stop_mm;
  std::optional<double> sensor_stop_mm;
};

struct StopCsvResult {
  std::vector<StopRun> runs;
  std::string error;  // "line 4: ..." when the CSV is malformed; empty on success
};
StopCsvResult parse_stop_csv(const std::string& text);

struct TimingOptions {
  double confidence = 0.999;
  std::optional<double> v100_mm_s;  // default: the largest speed in the data
};

struct TimingFit {
  double v100_mm_s = 0.0;
  int travel_sign = 0;          // +1 when stops lie at larger coordinates with speed
  double c0_mm = 0, c1_mm = 0, c2_mm = 0;       // P = c0 - c1 i - c2 i^2 (along the travel)
  double se_c1_mm = 0, se_c2_mm = 0;
  double e0_mm = 0, t_d_s = 0, se_t_d_s = 0;    // difference = e0 + t_d v
  int beam_runs = 0, paired_runs = 0;
  double k_beam = 0, k_pair = 0;                // t quantiles used
  double t_r_s = 0, t_r_ci_s = 0;
  double a_mm_s2 = 0, a_ci_mm_s2 = 0;           // a_ci <= 0: toward the smaller deceleration
  double t_d_ci_s = 0;
  // false when t_d_s < 0: t_d_s is then only the estimate, t_d_s + t_d_ci_s its
  // one-sided upper bound, and the detection time must come from elsewhere.
  bool t_d_identifiable = true;
};

struct TimingResult {
  std::optional<TimingFit> fit;
  std::string error;  // too few points, negative reaction time, non-positive deceleration, ...
};
TimingResult fit_stop_positions(const std::vector<StopRun>& runs, const TimingOptions& opt);

}  // namespace ssm::core::evaluation
