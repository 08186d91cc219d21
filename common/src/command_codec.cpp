#include "ssm/common/command_codec.hpp"

#include <algorithm>
#include <iterator>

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
  if (std::any_of(std::begin(msg.auth_tag), std::end(msg.auth_tag), [](std::uint8_t b) { return b != 0; })) {
    core::AuthTag tag;
    std::copy(std::begin(msg.auth_tag), std::end(msg.auth_tag), tag.begin());
    in.tag = tag;
  }
  return in;
}

ssm::ssm_command_t encode_command(const core::CommandFields& c, const std::optional<core::AuthTag>& tag) {
  ssm::ssm_command_t msg{};
  msg.utime = c.utime;
  msg.sender_seq = c.seq;
  msg.sent_utime = c.utime;
  msg.sender = c.sender;
  msg.op = static_cast<int8_t>(c.op);
  msg.speed_limit_m_s = c.speed_limit_m_s;
  msg.reason = c.reason;
  msg.object_id = c.object_id;
  msg.robot_circle = c.robot_circle;
  std::fill(std::begin(msg.auth_tag), std::end(msg.auth_tag), 0);
  if (tag) std::copy(tag->begin(), tag->end(), std::begin(msg.auth_tag));
  return msg;
}

}  // namespace ssm::common
