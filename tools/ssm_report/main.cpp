// ssm_report LOG --out DIR: approach events, pass/fail and productivity of a trial.
#include <CLI/CLI.hpp>

#include "report.hpp"
#include "ssm/common/process.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "Trial report (docs/DESIGN.md#trial-report-and-analysis-tools): finds each approach event in an LCM log from GROUND_TRUTH and\n"
      "measures minimum distance, pause and contact thresholds, stop issue, stopping time and distance,\n"
      "speed at the contact threshold. Writes DIR/report.json and PNG plots.\n"
      "Exit status: 0 all events stopped before contact, 1 some event failed, 2 unreadable input."};
  std::string log, out, log_level = "info";
  ssm::tools::ReportOptions opt;
  double approach = -1.0, full_speed = -1.0;
  bool no_plots = false;
  app.add_option("LOG", log, "LCM log file of the trial")->required();
  app.add_option("--out", out, "output directory (created if missing)")->required();
  app.add_option("--approach-m", approach,
                 "fixed approach threshold [m]; default: the pause threshold S in force (SSM_STATUS)")
      ->check(CLI::PositiveNumber);
  app.add_option("--fallback-approach-m", opt.events.fallback_approach_m,
                 "approach threshold [m] while no pause threshold is known")
      ->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--hysteresis-m", opt.events.hysteresis_m,
                 "an event ends when the distance exceeds its threshold by this [m]")
      ->capture_default_str()->check(CLI::NonNegativeNumber);
  app.add_option("--stopped-speed-m-s", opt.events.stopped_speed_m_s, "|v| at or below this is at rest [m/s]")
      ->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--full-speed-m-s", full_speed, "speed counted as full speed [m/s]; default: highest in the log")
      ->check(CLI::PositiveNumber);
  app.add_option("--full-speed-tolerance", opt.full_speed_tolerance,
                 "fraction below full speed still counted as full")
      ->capture_default_str()->check(CLI::Range(0.0, 1.0));
  app.add_option("--truth-channel", opt.channels.truth, "ground-truth channel")->capture_default_str();
  app.add_option("--status-channel", opt.channels.status, "monitor status channel")->capture_default_str();
  app.add_option("--command-channel", opt.channels.command, "monitor command channel")->capture_default_str();
  app.add_option("--event-margin-s", opt.event_plot_margin_s, "time shown before and after each event plot [s]")
      ->capture_default_str()->check(CLI::NonNegativeNumber);
  app.add_flag("--no-plots", no_plots, "write report.json only");
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error")->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : ssm::tools::kExitError;
  }
  ssm::common::setup_logging("ssm_report", log_level);
  if (approach > 0) opt.events.approach_threshold_m = approach;
  if (full_speed > 0) opt.full_speed_m_s = full_speed;
  opt.plots = !no_plots;
  return ssm::tools::run_report(log, out, opt);
}
