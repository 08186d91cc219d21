#pragma once
// track_compare: CLEAR MOT, IDF1 and processing-time percentiles of one or more
// TRACKS channels of a log against its ground truth (docs/DESIGN.md#trial-report-and-analysis-tools).
//
// Alignment: every track list is one frame at its utime (the measurement time
// of its scans); the truth there is interpolated linearly between the two
// ground-truth samples around it (per human id; a human in only one of them
// is taken from the nearer). Lists farther than max_truth_gap_s from any
// truth sample are not scored (counted). Hypotheses are the confirmed and
// coasting tracks (tentative ones too with include_tentative). A FAULT list
// is a frame without hypotheses: its humans count as misses. Lag: per truth
// person, the distance to the track that follows it and the runs farther than
// a distance for longer than a duration (core::MotAccumulator).
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "ssm/core/evaluation/track_metrics.hpp"

namespace ssm::tools {

struct CompareOptions {
  std::string truth_channel = "GROUND_TRUTH";
  std::vector<std::string> tracks_channels;
  double gate_m = 0.5;
  bool include_tentative = false;
  double max_truth_gap_s = 0.1;
  core::LagOptions lag;    // a track farther than lag.distance_m from its person for longer than lag.duration_s
  // Score only what lies within this bearing sector (degrees, from the x axis
  // of the frame the tracks are in, counter-clockwise), truth and tracks
  // alike, as the public leg-tracker benchmark scores its general-tracking
  // bags; unset: everything.
  std::optional<std::pair<double, double>> sector_deg;
};

// Drops the truth and hypotheses of `f` whose bearing atan2(y, x) lies
// outside [min_deg, max_deg].
void keep_in_sector(core::MotFrame& f, double min_deg, double max_deg);

struct ChannelResult {
  std::string channel;
  std::string tracker_name;            // from the lists (the last seen)
  core::MotResult mot;
  std::int64_t lists = 0;              // track lists on the channel
  std::int64_t unscored = 0;           // lists without truth nearby
  std::int64_t degraded = 0, faults = 0;
  std::int64_t decode_errors = 0;
  double processing_p50_us = 0.0, processing_p99_us = 0.0, processing_max_us = 0.0;
};

struct CompareResult {
  std::int64_t truth_samples = 0;
  std::int64_t truth_decode_errors = 0;
  std::vector<ChannelResult> channels;   // in the order asked for
};

// Throws std::runtime_error when the log cannot be read.
CompareResult compare_tracks(const std::filesystem::path& log, const CompareOptions& opt);

std::string format_table(const CompareResult& r, double gate_m, const core::LagOptions& lag = {});
std::string to_json(const CompareResult& r, const CompareOptions& opt);

}  // namespace ssm::tools
