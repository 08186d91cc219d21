// ssm_calc separation | danger | timing: the monitor's formulas by hand (docs/DESIGN.md#trial-report-and-analysis-tools).
#include <iostream>

#include "tools/ssm_calc/calc.hpp"

int main(int argc, char** argv) {
  CLI::App app{"ssm_calc: protective separation distance, danger index and stop-position timing\n"
               "calibration (docs/DESIGN.md#separation-monitoring), as the monitor computes them."};
  app.require_subcommand(1);
  ssm::calc::SeparationArgs sep;
  ssm::calc::DangerArgs danger;
  ssm::calc::TimingArgs timing;
  CLI::App* s = app.add_subcommand("separation", "S = K_H (T_R + T_B) + K_R T_R + B + C and its terms");
  ssm::calc::add_separation(*s, sep);
  CLI::App* d = app.add_subcommand(
      "danger", "danger indices, admissible speeds, and admissible effective mass per speed for critical forces");
  ssm::calc::add_danger(*d, danger);
  CLI::App* t = app.add_subcommand("timing", "reaction time, deceleration and detection time from stop positions");
  ssm::calc::add_timing(*t, timing);
  CLI11_PARSE(app, argc, argv);
  if (s->parsed()) return ssm::calc::run_separation(sep, std::cout, std::cerr);
  if (d->parsed()) return ssm::calc::run_danger(danger, std::cout, std::cerr);
  return ssm::calc::run_timing(timing, std::cout, std::cerr);
}
