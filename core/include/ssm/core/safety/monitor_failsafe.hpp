#pragma once
// Fail-safe checks of the monitor's inputs: every doubt ends in STOP with a
// specific reason (ssm_monitor/README.md lists them). Pure: `now_us` is an argument.
#include <optional>
#include <string>

#include "ssm/core/safety/monitor_config.hpp"
#include "ssm/core/safety/monitor_inputs.hpp"

namespace ssm::core::inline safety {

struct InputAges {
  double tracks_s = -1.0;     // -1 when not received
  double robot_s = -1.0;
  double occlusion_s = -1.0;
};
InputAges input_ages(const MonitorInputs& in, TimeUs now_us);

// Whether the decision needs an occlusion map (policy other than ignore).
bool needs_occlusion(const MonitorConfig& cfg);

// The reason to STOP, or nothing when every input is present, fresh,
// finite and consistent. Checked in this order: config, channel faults
// (rogue traffic, clock skew: MonitorInputs::channel_faults), missing input
// (start-up), tracker fault, time stamps in the future, stale inputs,
// non-finite values, contradictory values.
std::optional<std::string> failsafe_reason(const MonitorConfig& cfg, const MonitorInputs& in,
                                           TimeUs now_us);

}  // namespace ssm::core::safety
