#pragma once
// The one ssm_command_t <-> core::CommandFields codec, shared by the monitor
// (publishes), the bridge (receives) and robot_bridge_sendcmd. Authentication
// is not the codec's business: the trailer (sender, sender_seq, sent_utime,
// auth_tag) is filled and signed by common::MessageSigner and checked on the
// received bytes by common::SignedInput (docs/authentication.md); the codec
// only copies sender and sender_seq into the fields for logs and the gate.
#include "ssm/core/command_auth.hpp"
#include "ssm/ssm_command_t.hpp"

namespace ssm::common {

struct DecodedCommand {
  core::CommandFields fields;
  bool op_known = true;  // false: an op outside OP_*, read as STOP
};

// An unknown op becomes STOP (fail closed).
DecodedCommand decode_command(const ssm::ssm_command_t& msg);

// The command fields; the trailer stays empty (unsigned) until a MessageSigner signs it.
ssm::ssm_command_t encode_command(const core::CommandFields& c);

}  // namespace ssm::common
