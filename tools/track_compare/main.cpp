// track_compare LOG --truth GROUND_TRUTH --tracks CH1,CH2: tracker comparison.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <fstream>
#include <iostream>

#include "ssm/common/process.hpp"
#include "track_compare.hpp"

int main(int argc, char** argv) {
  using namespace ssm;
  CLI::App app{
      "Tracker comparison (docs/DESIGN.md#trial-report-and-analysis-tools): CLEAR MOT (MOTA, MOTP with a distance gate), IDF1, ID\n"
      "switches, false positives, misses, processing-time p50/p99 and lag events (a track farther than\n"
      "--lag-distance-m from its person for longer than --lag-duration-s) per TRACKS channel of a log\n"
      "against its ground truth; a table on stdout and optionally JSON. Exit status: 0 done, 2 unusable input."};
  tools::CompareOptions opt;
  std::string log, json, log_level = "info";
  app.add_option("LOG", log, "LCM log with ground truth and track lists")->required()->check(CLI::ExistingFile);
  app.add_option("--truth", opt.truth_channel, "ground-truth channel (ground_truth_t)")->capture_default_str();
  app.add_option("--tracks", opt.tracks_channels, "track_list_t channels to compare, comma separated")
      ->required()->delimiter(',');
  app.add_option("--gate-m", opt.gate_m, "match distance gate")->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--max-truth-gap-s", opt.max_truth_gap_s, "lists farther than this from any truth sample are not scored")
      ->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--lag-distance-m", opt.lag.distance_m, "a lag: the track farther than this from its person...")
      ->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--lag-duration-s", opt.lag.duration_s, "...for longer than this, continuously")
      ->capture_default_str()->check(CLI::PositiveNumber);
  std::vector<double> sector;
  app.add_option("--sector", sector,
                 "MIN_DEG MAX_DEG: score only truth and tracks whose bearing from the origin lies within (the "
                 "leg-tracker benchmark's general-tracking sector)")
      ->expected(2);
  app.add_flag("--include-tentative", opt.include_tentative, "score tentative tracks too (default: confirmed and coasting)");
  app.add_option("--json", json, "also write the results as JSON to FILE");
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  if (!sector.empty()) {
    if (!(sector[0] < sector[1]) || sector[0] < -180.0 || sector[1] > 180.0) {
      std::cerr << "--sector " << sector[0] << " " << sector[1] << ": needs -180 <= MIN_DEG < MAX_DEG <= 180\n";
      return 2;
    }
    opt.sector_deg = std::make_pair(sector[0], sector[1]);
  }
  common::setup_logging("track_compare", log_level);
  try {
    const auto r = tools::compare_tracks(log, opt);
    if (r.truth_samples == 0) {
      spdlog::critical("{}: no ground truth on {}", log, opt.truth_channel);
      return 2;
    }
    std::cout << tools::format_table(r, opt.gate_m, opt.lag);
    if (!json.empty()) {
      std::ofstream out(json);
      out << tools::to_json(r, opt);
      if (!out) {
        spdlog::critical("cannot write {}", json);
        return 2;
      }
    }
    return 0;
  } catch (const std::exception& e) {
    spdlog::critical("{}", e.what());
    return 2;
  }
}
