#include <fstream>
#include <optional>
#include <ostream>
#include <sstream>

#include "ssm/common/json_writer.hpp"
#include "ssm/core/evaluation/timing_regression.hpp"
#include "tools/ssm_calc/calc.hpp"

namespace ssm::calc {

void add_timing(CLI::App& sub, TimingArgs& a) {
  sub.add_option("--csv", a.csv_file,
                 "CSV with header speed,beam_stop,sensor_stop (mm/s, mm, mm; an empty cell means no run)")
      ->required();
  sub.add_option("--confidence", a.confidence, "one-sided confidence of the intervals (default 0.999)")
      ->check(CLI::Range(0.5, 1.0));
  sub.add_option("--v100", a.v100_mm_s, "V_100, the speed of i = 1 (mm/s; default the largest speed in the CSV)")
      ->check(CLI::PositiveNumber);
}

int run_timing(const TimingArgs& a, std::ostream& out, std::ostream& err) {
  std::ifstream in(a.csv_file);
  if (!in) {
    err << "ssm_calc timing: cannot read '" << a.csv_file << "'\n";
    return 1;
  }
  std::stringstream buf;
  buf << in.rdbuf();
  const core::StopCsvResult csv = core::parse_stop_csv(buf.str());
  if (!csv.error.empty()) {
    err << "ssm_calc timing: " << a.csv_file << ": " << csv.error << "\n";
    return 1;
  }
  core::TimingOptions opt;
  opt.confidence = a.confidence;
  opt.v100_mm_s = a.v100_mm_s;
  const core::TimingResult r = core::fit_stop_positions(csv.runs, opt);
  if (!r.fit) {
    err << "ssm_calc timing: " << a.csv_file << ": " << r.error << "\n";
    return 1;
  }
  const core::TimingFit& f = *r.fit;
  // Intervals are one-sided: t_r + t_r_ci and t_d + t_d_ci are the upper bounds,
  // a + a_ci (a_ci <= 0) the lower bound of the deceleration.
  const double t_d_upper_s = f.t_d_s + f.t_d_ci_s;
  std::optional<double> t_d_s, t_d_ci_s;  // null when the data cannot tell t_d
  if (f.t_d_identifiable) {
    t_d_s = f.t_d_s;
    t_d_ci_s = f.t_d_ci_s;
  } else {
    // t_r and a come from the beam runs alone and stand; t_d does not.
    err << "ssm_calc timing: " << a.csv_file
        << ": warning: detection time not identifiable: the sensor stop lies no farther past the beam stop"
        << " at higher speed (fitted t_d = " << f.t_d_s << " s, se " << f.se_t_d_s << " s); t_d <= " << t_d_upper_s
        << " s at one-sided confidence " << a.confidence
        << (t_d_upper_s < 0.0 ? ", below 0: check the sensor_stop column" : "")
        << "; take the detection time from another measurement\n";
  }
  const common::Json coefficients = {{"c0_mm", f.c0_mm},       {"c1_mm", f.c1_mm},   {"c2_mm", f.c2_mm},
                                     {"se_c1_mm", f.se_c1_mm}, {"se_c2_mm", f.se_c2_mm}, {"e0_mm", f.e0_mm},
                                     {"t_d_s", f.t_d_s},       {"se_t_d_s", f.se_t_d_s}, {"k_beam", f.k_beam},
                                     {"k_pair", f.k_pair}};
  const common::Json j = {
      {"t_r_s", f.t_r_s},
      {"t_r_ci_s", f.t_r_ci_s},
      {"a_m_s2", f.a_mm_s2 / 1000.0},
      {"a_ci_m_s2", f.a_ci_mm_s2 / 1000.0},
      {"t_d_s", t_d_s},
      {"t_d_ci_s", t_d_ci_s},
      {"detection_identifiable", f.t_d_identifiable},
      {"detection_estimate_s", f.t_d_s},
      {"detection_upper_bound_s", t_d_upper_s},
      {"confidence", a.confidence},
      {"v100_mm_s", f.v100_mm_s},
      {"travel_sign", f.travel_sign},
      {"beam_runs", f.beam_runs},
      {"paired_runs", f.paired_runs},
      {"coefficients", coefficients},
      {"model", "beam_stop = c0 + s (c1 i + c2 i^2), i = speed / v100, s = travel_sign; "
                "sensor_stop - beam_stop = s (e0 + t_d speed)"}};
  out << common::json_text(j, common::JsonLayout::kIndented) << '\n';
  return 0;
}

}  // namespace ssm::calc
