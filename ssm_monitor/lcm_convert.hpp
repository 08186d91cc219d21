#pragma once
// The one place where ssm_monitor converts between core and LCM types.
#include <string>

#include "ssm/core/safety/monitor_decision.hpp"
#include "ssm/core/safety/monitor_inputs.hpp"
#include "ssm/occlusion_map_t.hpp"
#include "ssm/robot_circles_t.hpp"
#include "ssm/ssm_status_t.hpp"
#include "ssm/track_list_t.hpp"

namespace ssm::monitor {

// A status outside track_list_t.STATUS_* is read as FAULT (fail closed).
core::TracksInput from_lcm(const ssm::track_list_t& msg);
// A negative ncircles etc. cannot occur after a successful decode; NaNs are
// passed through and caught by the fail-safe checks.
core::RobotInput from_lcm(const ssm::robot_circles_t& msg);
core::OcclusionInput from_lcm(const ssm::occlusion_map_t& msg);

// SSM_COMMAND (core::CommandFields -> ssm_command_t) is converted by the codec
// shared with the bridge: ssm/common/command_codec.hpp.

ssm::ssm_status_t to_lcm(const core::Decision& d, core::SeparationMode mode, core::TimeUs utime);

}  // namespace ssm::monitor
