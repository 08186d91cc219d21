#include <fstream>
#include <ostream>
#include <sstream>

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
  const auto n = json_number;
  // Intervals are one-sided: t_r + t_r_ci and t_d + t_d_ci are the upper bounds,
  // a + a_ci (a_ci <= 0) the lower bound of the deceleration.
  out << "{\n"
      << "  \"t_r_s\": " << n(f.t_r_s) << ",\n"
      << "  \"t_r_ci_s\": " << n(f.t_r_ci_s) << ",\n"
      << "  \"a_m_s2\": " << n(f.a_mm_s2 / 1000.0) << ",\n"
      << "  \"a_ci_m_s2\": " << n(f.a_ci_mm_s2 / 1000.0) << ",\n"
      << "  \"t_d_s\": " << n(f.t_d_s) << ",\n"
      << "  \"t_d_ci_s\": " << n(f.t_d_ci_s) << ",\n"
      << "  \"confidence\": " << n(a.confidence) << ",\n"
      << "  \"v100_mm_s\": " << n(f.v100_mm_s) << ",\n"
      << "  \"travel_sign\": " << f.travel_sign << ",\n"
      << "  \"beam_runs\": " << f.beam_runs << ",\n"
      << "  \"paired_runs\": " << f.paired_runs << ",\n"
      << "  \"coefficients\": {\"c0_mm\": " << n(f.c0_mm) << ", \"c1_mm\": " << n(f.c1_mm) << ", \"c2_mm\": "
      << n(f.c2_mm) << ", \"se_c1_mm\": " << n(f.se_c1_mm) << ", \"se_c2_mm\": " << n(f.se_c2_mm)
      << ", \"e0_mm\": " << n(f.e0_mm) << ", \"t_d_s\": " << n(f.t_d_s) << ", \"se_t_d_s\": " << n(f.se_t_d_s)
      << ", \"k_beam\": " << n(f.k_beam) << ", \"k_pair\": " << n(f.k_pair) << "},\n"
      << "  \"model\": \"beam_stop = c0 + s (c1 i + c2 i^2), i = speed / v100, s = travel_sign; "
         "sensor_stop - beam_stop = s (e0 + t_d speed)\"\n"
      << "}\n";
  return 0;
}

}  // namespace ssm::calc
