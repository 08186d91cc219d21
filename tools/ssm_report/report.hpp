#pragma once
// The trial report: events and summary from a log, report.json and PNG plots.
#include <filesystem>
#include <optional>
#include <string>

#include "log_inputs.hpp"
#include "ssm/core/evaluation/trial_metrics.hpp"

namespace ssm::tools {

struct ReportOptions {
  ReportChannels channels;
  core::EventParams events;
  std::optional<double> full_speed_m_s;    // else the highest speed in the log
  double full_speed_tolerance = 0.05;
  double event_plot_margin_s = 2.0;        // shown before and after each event
  bool plots = true;
};

struct Report {
  LogInputs inputs;
  std::vector<core::ApproachEvent> events;
  core::TrialSummary summary;
};

Report make_report(LogInputs inputs, const ReportOptions& opt);

std::string report_to_json(const Report& r, const std::string& log_name);

// Writes trial.png and event_<k>.png (k from 1) into dir; returns the file names.
std::vector<std::string> write_plots(const Report& r, const ReportOptions& opt,
                                     const std::filesystem::path& dir);

// Exit codes of ssm_report.
constexpr int kExitPass = 0;      // every event stopped before contact
constexpr int kExitFailure = 1;   // some event failed
constexpr int kExitError = 2;     // the log could not be read or holds no ground truth

// The whole tool: read, measure, write DIR/report.json and plots. Returns an exit code.
int run_report(const std::filesystem::path& log, const std::filesystem::path& out_dir,
               const ReportOptions& opt);

}  // namespace ssm::tools
