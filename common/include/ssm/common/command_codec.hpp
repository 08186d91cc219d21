#pragma once
// The one ssm_command_t <-> core::CommandFields codec, shared by the monitor
// (signs and publishes), the bridge (receives and verifies) and
// robot_bridge_sendcmd, so that what is signed and what is checked can never
// be converted in two different ways (core/command_auth.hpp signs the fields).
#include <optional>

#include "ssm/core/command_auth.hpp"
#include "ssm/ssm_command_t.hpp"

namespace ssm::common {

struct DecodedCommand {
  core::CommandFields fields;
  std::optional<core::AuthTag> tag;  // present only when auth_valid == 1
  bool op_known = true;              // false: an op outside OP_*, read as STOP
};

// An unknown op becomes STOP (fail closed); its tag can then not match, so it
// is obeyed as an unauthenticated STOP and can never move the robot. An
// auth_valid other than 1 means unsigned: the tag bytes are ignored.
DecodedCommand decode_command(const ssm::ssm_command_t& msg);

// `tag` empty: unsigned (auth_valid 0, auth_tag all zero).
ssm::ssm_command_t encode_command(const core::CommandFields& c, const std::optional<core::AuthTag>& tag);

}  // namespace ssm::common
