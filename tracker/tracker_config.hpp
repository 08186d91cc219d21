#pragma once
// The tracker's configuration file (config/tracker/*.yaml), validated at start:
// every problem is listed with its key path and the process exits.
//
//   cell: ../cells/nist_testbed.yaml      # cell config, scenario, or inline mapping
//   background: FILE                     # optional; --background overrides
//   impl: legs                           # optional, default legs; --impl overrides
//   channels: {tracks: TRACKS, occlusion: OCCLUSION, scan_prefix: SCAN_, health: HEALTH}
//   assembler: {max_wait_s: 0.03, silent_timeout_s: 0.2}
//   scan_check: {absurd_factor: 1.5}
//   fault_period_s: 0.04                 # FAULT lists while every scanner is silent
//   health_rate_hz: 2
//   record_timeout_s: 30                 # --record-background gives up after this
//   pipeline:                            # every key optional, defaults as in core
//     background_tolerance_m, occlusion_every_n_frames,
//     cluster: {jump_m, max_gap_beams, cluster_tolerance_m, max_points}
//     legs: {min_points, min_width_m, max_width_m, merge_distance_m,
//            max_leg_separation_m, leg_radius_m, min_radius_m}
//     tracks: {accel_var_m2_s4, meas_var_m2, init_vel_var_m2_s2, gate_mahalanobis2,
//              gate_distance_m, confirm_hits, confirm_window, coast_timeout_s,
//              tentative_timeout_s, radius_smoothing}
//     occlusion: {same_range_m, max_merge_span_rad, min_area_m2}
#include <filesystem>
#include <optional>
#include <string>

#include "ssm/core/cell_config.hpp"
#include "ssm/core/frame_assembler.hpp"
#include "ssm/core/tracker_pipeline.hpp"

namespace ssm::tracker {

struct TrackerChannels {
  std::string tracks = "TRACKS";
  std::string occlusion = "OCCLUSION";
  std::string scan_prefix = "SCAN_";
  std::string health = "HEALTH";
};

struct TrackerConfig {
  core::CellConfig cell;
  std::filesystem::path background_file;   // empty when none configured
  std::string impl = "legs";
  TrackerChannels channels;
  core::AssemblerParams assembler;
  double absurd_factor = 1.5;
  double fault_period_s = 0.04;
  double health_rate_hz = 2.0;
  double record_timeout_s = 30.0;
  core::PipelineParams pipeline;

  std::string scan_channel(const std::string& scanner_id) const {
    return channels.scan_prefix + scanner_id;
  }
};

// Loads and validates the file; `cell_file` (a cell config or a scenario, its
// `cell:` section) replaces the file's cell when given. Throws config::ConfigError.
TrackerConfig load_tracker_config(const std::filesystem::path& file,
                                  const std::optional<std::filesystem::path>& cell_file = {});

// Reads the `pipeline` mapping (also used by tests and benchmarks).
core::PipelineParams read_pipeline_params(const config::Reader& r);

}  // namespace ssm::tracker

namespace ssm::tracker {
// Loads a background file and checks it against the cell's scanner geometry;
// throws config::ConfigError listing every format problem or mismatch.
core::Background load_matching_background(const std::filesystem::path& file, const core::CellConfig& cell);
}  // namespace ssm::tracker
