#pragma once
// The one place ssm_report converts LCM messages into core samples.
#include <optional>

#include "ssm/core/evaluation/approach_events.hpp"
#include "ssm/ground_truth_t.hpp"
#include "ssm/ssm_command_t.hpp"
#include "ssm/ssm_status_t.hpp"

namespace ssm::tools {

// None when the sample is unusable (a non-finite position or speed).
// The distance is the message's min_distance_m when >= 0, else computed from
// the humans; none without humans.
std::optional<core::TruthSample> to_truth_sample(const ssm::ground_truth_t& m);

// S of the decisive pair; without one (decisive_pair -1 or out of range), the
// S of the pair with the smallest margin D - S; none without pairs.
core::ThresholdSample to_threshold_sample(const ssm::ssm_status_t& m);

// None for an op that is not RESUME, SLOW or STOP.
std::optional<core::CommandSample> to_command_sample(const ssm::ssm_command_t& m);

}  // namespace ssm::tools
