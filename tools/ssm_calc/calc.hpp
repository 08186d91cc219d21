#pragma once
// ssm_calc subcommands: each fills its options on a CLI11 subcommand and runs
// when that subcommand was given, printing to out (errors to err). Return
// value: the process exit code (0 ok, 1 bad input data).
#include <CLI/CLI.hpp>

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace ssm::calc {

struct SeparationArgs {
  double k_h_m_s = 0, k_r_m_s = 0, t_r_s = 0, a_m_s2 = 0, c_m = 0;
  bool json = false;
};
void add_separation(CLI::App& sub, SeparationArgs& a);
int run_separation(const SeparationArgs& a, std::ostream& out, std::ostream& err);

struct DangerArgs {
  std::vector<double> mass_matrix_kg;   // 9 values, row-major (else robot_mass_kg)
  std::optional<double> robot_mass_kg;
  std::vector<double> direction{1.0, 0.0, 0.0};  // u for the effective mass
  double human_mass_kg = 5.0;
  double stiffness_n_m = 250000.0;
  double speed_m_s = 0.25;
  double distance_m = 1.0;
  double stop_time_s = 0.51;
  double critical_force_n = 130.0;
  std::string body_region;
  double hic_limit = 250.0;
  double hic_duration_s = 0.025;
  std::string model = "mass_spring";
  std::vector<double> weights{1.0, 1.0, 1.0};
  std::vector<double> forces_n;          // table rows; default: the body-region table
  std::vector<double> speeds_m_s{0.1, 0.25, 0.5, 1.0, 1.5, 2.0};
  bool json = false;
};
void add_danger(CLI::App& sub, DangerArgs& a);
int run_danger(const DangerArgs& a, std::ostream& out, std::ostream& err);

struct TimingArgs {
  std::string csv_file;
  double confidence = 0.999;
  std::optional<double> v100_mm_s;
};
void add_timing(CLI::App& sub, TimingArgs& a);
int run_timing(const TimingArgs& a, std::ostream& out, std::ostream& err);

}  // namespace ssm::calc
