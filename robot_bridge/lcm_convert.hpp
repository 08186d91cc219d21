#pragma once
// The one place where robot_bridge converts between core and LCM types.
#include <optional>
#include <vector>

#include "ssm/core/command_auth.hpp"
#include "ssm/core/robot_circles.hpp"
#include "ssm/core/robot_line.hpp"
#include "ssm/robot_circles_t.hpp"
#include "ssm/robot_state_t.hpp"
#include "ssm/ssm_command_t.hpp"

namespace ssm::robot_bridge {

struct IncomingCommand {
  core::CommandFields fields;
  std::optional<core::AuthTag> tag;  // present when auth_valid == 1
  bool op_known = true;              // false: an op outside OP_*, read as STOP
};

// An unknown op becomes STOP (fail closed); its tag can then not match, so it
// is obeyed as an unauthenticated STOP and can never move the robot.
IncomingCommand from_lcm(const ssm::ssm_command_t& msg);
ssm::ssm_command_t to_lcm(const core::CommandFields& c, const std::optional<core::AuthTag>& tag);

ssm::robot_state_t to_lcm(const core::robot_line::State& s, core::TimeUs utime, core::TimeUs controller_utime,
                          std::int64_t last_ack_seq);
ssm::robot_circles_t to_lcm(const std::vector<core::RobotCircle>& circles, const core::robot_line::State& s,
                            core::TimeUs utime);

}  // namespace ssm::robot_bridge
