#pragma once
// The fields of a robot command (ssm_command_t) as core sees them. Who may
// send what is decided by core/safety/command_gate.hpp; the message itself is
// authenticated like every safety message, by the HMAC trailer over its LCM
// encoding (core/base/message_auth.hpp, common/signed_channel.hpp,
// docs/authentication.md). The ssm_command_t <-> CommandFields conversion is
// common/command_codec.hpp.
#include <cstdint>
#include <string>

#include "ssm/core/base/time.hpp"

namespace ssm::core::inline safety {

// ssm_command_t.OP_* values.
enum class CommandOp : std::int8_t { kResume = 0, kSlow = 1, kStop = 2 };

struct CommandFields {
  TimeUs utime = 0;        // when the sender made the decision (its clock)
  std::int64_t seq = 0;    // the trailer's sender_seq (for logs)
  std::string sender;      // the trailer's sender as claimed (authenticated only when the verdict says so)
  CommandOp op = CommandOp::kStop;
  double speed_limit_m_s = 0.0;
  std::string reason;
  std::int32_t object_id = -1;
  std::string robot_circle;
};

}  // namespace ssm::core::safety
