#include "ssm/common/command_codec.hpp"

namespace ssm::common {

DecodedCommand decode_command(const ssm::ssm_command_t& msg) {
  DecodedCommand in;
  core::CommandFields& c = in.fields;
  c.utime = msg.utime;
  c.seq = msg.sender_seq;
  c.sender = msg.sender;
  switch (msg.op) {
    case ssm::ssm_command_t::OP_RESUME: c.op = core::CommandOp::kResume; break;
    case ssm::ssm_command_t::OP_SLOW: c.op = core::CommandOp::kSlow; break;
    case ssm::ssm_command_t::OP_STOP: c.op = core::CommandOp::kStop; break;
    default:
      c.op = core::CommandOp::kStop;
      in.op_known = false;
  }
  c.speed_limit_m_s = msg.speed_limit_m_s;
  c.reason = msg.reason;
  c.object_id = msg.object_id;
  c.robot_circle = msg.robot_circle;
  return in;
}

ssm::ssm_command_t encode_command(const core::CommandFields& c) {
  ssm::ssm_command_t msg{};
  msg.utime = c.utime;
  msg.op = static_cast<int8_t>(c.op);
  msg.speed_limit_m_s = c.speed_limit_m_s;
  msg.reason = c.reason;
  msg.object_id = c.object_id;
  msg.robot_circle = c.robot_circle;
  msg.sender = c.sender;
  msg.sender_seq = c.seq;
  msg.sent_utime = c.utime;
  return msg;
}

}  // namespace ssm::common
