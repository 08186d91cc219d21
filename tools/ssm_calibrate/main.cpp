// ssm_calibrate: scanner-to-scanner ICP registration and tracker-to-robot rigid fit.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <iostream>

#include "calibrate.hpp"
#include "ssm/common/process.hpp"
#include "ssm/core/base/config.hpp"

int main(int argc, char** argv) {
  using namespace ssm;
  CLI::App app{"Calibration (docs/DESIGN.md#tracker-pipeline). Exit status: 0 good fit, 1 fit rejected, 2 bad input."};
  app.require_subcommand(1);
  std::string log_level = "info";
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error")->capture_default_str();

  auto* sc = app.add_subcommand(
      "scanners",
      "register a source scanner onto a target scanner by PCL ICP of their background echoes; prints\n"
      "the source scanner's pose in the robot frame and the residual; a fit that does not converge,\n"
      "keeps too few inliers or leaves a large residual (e.g. from a guess far off) is rejected");
  std::string source_bg, target_bg, source_id, target_id;
  std::vector<double> guess;
  core::IcpParams icp;
  sc->add_option("SOURCE_BACKGROUND", source_bg, "background file holding the source scanner")->required();
  sc->add_option("TARGET_BACKGROUND", target_bg, "background file holding the target scanner (may be the same)")
      ->required();
  sc->add_option("--source", source_id, "source scanner id")->required();
  sc->add_option("--target", target_id, "target scanner id (its pose in its file is trusted)")->required();
  sc->add_option("--guess", guess, "initial guess X,Y,YAW_DEG of the source (default: its pose in its file)")
      ->delimiter(',')->expected(3);
  sc->add_option("--max-correspondence-m", icp.max_correspondence_m, "ICP correspondence distance")
      ->capture_default_str()->check(CLI::PositiveNumber);
  sc->add_option("--max-rms-m", icp.max_rms_m, "largest accepted residual over inliers")
      ->capture_default_str()->check(CLI::PositiveNumber);
  sc->add_option("--min-inliers", icp.min_inlier_fraction, "smallest accepted inlier fraction")
      ->capture_default_str()->check(CLI::Range(0.0, 1.0));
  sc->add_option("--inlier-m", icp.inlier_distance_m, "a source point this close to a target point is an inlier")
      ->capture_default_str()->check(CLI::PositiveNumber);

  auto* rb = app.add_subcommand(
      "robot",
      "least-squares rigid 2-D transform tracker frame -> robot frame from >= 3 point pairs (CSV with\n"
      "header tracker_x_m,tracker_y_m,robot_x_m,robot_y_m); prints it and the residual of every pair");
  std::string csv;
  double max_residual = 0.05;
  rb->add_option("--pairs", csv, "CSV file of point pairs")->required();
  rb->add_option("--max-residual-m", max_residual, "reject the fit when a pair's residual exceeds this")
      ->capture_default_str()->check(CLI::PositiveNumber);

  CLI11_PARSE(app, argc, argv);
  common::setup_logging("ssm_calibrate", log_level);
  try {
    if (*sc) {
      const auto src = core::load_background(source_bg);
      const auto tgt = target_bg == source_bg ? src : core::load_background(target_bg);
      std::optional<core::Pose2> g;
      if (!guess.empty()) g = core::Pose2{guess[0], guess[1], core::deg_to_rad(guess[2])};
      const auto c = tools::calibrate_scanners(src, source_id, tgt, target_id, g, icp);
      std::cout << tools::format_scanner_calibration(c, source_id, target_id);
      return c.icp.ok ? 0 : 1;
    }
    const auto pairs = tools::read_point_pairs(csv);
    const auto fit = core::fit_rigid_2d(pairs.tracker, pairs.robot);
    std::cout << tools::format_rigid_fit(fit, pairs);
    if (fit.max_m > max_residual) {
      std::cout << "REJECTED: a residual exceeds " << max_residual << " m (mismeasured pair?)\n";
      return 1;
    }
    return 0;
  } catch (const config::ConfigError& e) {
    spdlog::error("{}", e.what());
    return 2;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
}
