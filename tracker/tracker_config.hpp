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
//   scans:                               # required: who may send each scanner's scans
//     key_files: [../keys/demo_cell.key] # one, or two during a key changeover
//     senders: {left: scanner_left, right: scanner_right}   # every scanner of the cell
//   auth: {max_age_s: 2.0, max_future_s: 0.2, max_clock_skew_s: 0.05, hold_s: 1.0}   # required
//   signing: {sender: tracker, key_file: ../keys/demo_cell.key}                       # required
//   static_map:                          # optional; required (every key) for `background: online`
//     {cell_size_m, extent_m, hit_log_odds, free_log_odds, occupied_log_odds, min_log_odds,
//      max_log_odds, decay_per_s, free_margin_m, max_free_range_m, track_clearance_m, person_travel_m, query_radius_m,
//      birth_max_log_odds, min_static_s}
//   pipeline:                            # every key optional, defaults as in core
//     background_tolerance_m, occlusion_every_n_frames,
//     cluster: {jump_m, max_gap_beams, cluster_tolerance_m, max_points}
//     legs: {min_points, min_width_m, max_width_m, merge_distance_m,
//            max_leg_separation_m, leg_radius_m, min_radius_m}
//     tracks: {accel_var_m2_s4, meas_var_m2, init_vel_var_m2_s2, one_leg_meas_var_m2,
//              lone_leg_meas_var_m2, leg_memory_s, both_legs_width_m, leg_spread_m,
//              leg_gate_m, gate_sigmas, gate_distance_m, step_reach_m, birth_exclusion_m,
//              lone_birth_exclusion_m, confirm_hits, confirm_s, coast_after_s,
//              coast_timeout_s, hidden_timeout_s, tentative_timeout_s, radius_smoothing}
//     visibility: {body_radius_m, occluder_margin_m}
//     occlusion: {same_range_m, max_merge_span_rad, min_area_m2}
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ssm/common/auth_config.hpp"
#include "ssm/common/signed_channel.hpp"

#include "ssm/core/cell/cell_config.hpp"
#include "ssm/core/tracking/frame_assembler.hpp"
#include "ssm/core/tracking/tracker_pipeline.hpp"

namespace ssm::tracker {

struct TrackerChannels {
  std::string tracks = "TRACKS";
  std::string occlusion = "OCCLUSION";
  std::string scan_prefix = "SCAN_";
  std::string health = "HEALTH";
};

// How scans are authenticated (docs/authentication.md).
struct ScanAuth {
  std::vector<core::AuthKey> keys;              // accepted on every scan channel
  std::map<std::string, std::string> senders;   // scanner id -> the one accepted sender
  double max_age_s = 0.0;        // scan utime older than now - this: rejected (out_of_window)
  double max_future_s = 0.0;     // newer than now + this: rejected
  double max_clock_skew_s = 0.0; // a scanner host's clock ahead by more: TRACKS FAULT ("clock skew")
  double hold_s = 0.0;           // TRACKS stay FAULT this long after a channel's last rejection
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
  core::PipelineParams pipeline;      // pipeline.static_map from the `static_map:` section
  bool static_map_configured = false; // the `static_map:` section was given
  ScanAuth scan_auth;
  common::SigningConfig signing;   // TRACKS and OCCLUSION are signed with this

  // The verification settings of scanner `scanner_id`'s channel.
  common::InputAuth scan_input_auth(const std::string& scanner_id) const;

  std::string scan_channel(const std::string& scanner_id) const {
    return channels.scan_prefix + scanner_id;
  }
};

// Loads and validates the file; `cell_file` (a cell config or a scenario, its
// `cell:` section) replaces the file's cell when given. Throws config::ConfigError.
TrackerConfig load_tracker_config(const std::filesystem::path& file,
                                  const std::optional<std::filesystem::path>& cell_file = {});

// A trained leg classifier (tools/ssm_train_legs) from its file. Throws
// std::runtime_error ("cannot read FILE") or std::invalid_argument ("FILE: why").
std::shared_ptr<const core::LegClassifier> load_leg_classifier(const std::filesystem::path& model);
// Reads the `pipeline` mapping (also used by tests and benchmarks).
// `file`: the configuration's own path (a classifier model's relative path is resolved from it).
core::PipelineParams read_pipeline_params(const config::Reader& r, const std::filesystem::path& file);
// Reads the `static_map` mapping: every key required (no silent defaults for
// what decides which echoes may be a person).
core::StaticMapParams read_static_map_params(const config::Reader& r);

// The background a `--background` / `background:` value names: `none`,
// `online` (needs the `static_map:` section) or a file matching the cell.
// Throws config::ConfigError.
core::Background background_for(const TrackerConfig& cfg, const std::filesystem::path& value);

}  // namespace ssm::tracker

namespace ssm::tracker {
// Loads a background file and checks it against the cell's scanner geometry;
// throws config::ConfigError listing every format problem or mismatch.
core::Background load_matching_background(const std::filesystem::path& file, const core::CellConfig& cell);
}  // namespace ssm::tracker
