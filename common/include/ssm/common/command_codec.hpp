#pragma once
// The one ssm_command_t <-> core::CommandFields conversion, shared by the
// monitor (publishes), the bridge (receives) and robot_bridge_sendcmd. No
// authentication here: the message is signed and verified like every safety
// message, over its LCM encoding (common/signed_channel.hpp: MessageSigner
// fills the trailer and the tag, SignedInput checks them).
#include "ssm/core/safety/command_auth.hpp"
#include "ssm/ssm_command_t.hpp"

namespace ssm::common {

struct DecodedCommand {
  core::CommandFields fields;  // sender and seq as the trailer claims them
  bool op_known = true;        // false: an op outside OP_*, read as STOP
};

// An unknown op becomes STOP (fail closed): it can never move the robot.
DecodedCommand decode_command(const ssm::ssm_command_t& msg);

// The command fields, and the trailer's sender and sender_seq from c.sender
// and c.seq (a MessageSigner overwrites both when it signs); sent_utime =
// c.utime and an all-zero auth_tag (unsigned).
ssm::ssm_command_t encode_command(const core::CommandFields& c);

}  // namespace ssm::common
