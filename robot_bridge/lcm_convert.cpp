#include "robot_bridge/lcm_convert.hpp"

#include <algorithm>

namespace ssm::robot_bridge {

IncomingCommand from_lcm(const ssm::ssm_command_t& msg) {
  IncomingCommand in;
  core::CommandFields& c = in.fields;
  c.utime = msg.utime;
  c.seq = msg.seq;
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
  if (msg.auth_valid == 1) {
    core::AuthTag tag;
    std::copy(std::begin(msg.auth_tag), std::end(msg.auth_tag), tag.begin());
    in.tag = tag;
  }
  return in;
}

ssm::ssm_command_t to_lcm(const core::CommandFields& c, const std::optional<core::AuthTag>& tag) {
  ssm::ssm_command_t msg{};
  msg.utime = c.utime;
  msg.seq = c.seq;
  msg.sender = c.sender;
  msg.op = static_cast<int8_t>(c.op);
  msg.speed_limit_m_s = c.speed_limit_m_s;
  msg.reason = c.reason;
  msg.object_id = c.object_id;
  msg.robot_circle = c.robot_circle;
  msg.auth_valid = tag ? 1 : 0;
  std::fill(std::begin(msg.auth_tag), std::end(msg.auth_tag), 0);
  if (tag) std::copy(tag->begin(), tag->end(), std::begin(msg.auth_tag));
  return msg;
}

ssm::robot_state_t to_lcm(const core::robot_line::State& s, core::TimeUs utime, core::TimeUs controller_utime,
                          std::int64_t last_ack_seq) {
  ssm::robot_state_t m{};
  m.utime = utime;
  m.controller_utime = controller_utime;
  m.seq = s.seq;
  m.tcp_x_m = s.tcp_xyz_m[0];
  m.tcp_y_m = s.tcp_xyz_m[1];
  m.tcp_z_m = s.tcp_xyz_m[2];
  m.tcp_roll_rad = s.tcp_rpy_rad[0];
  m.tcp_pitch_rad = s.tcp_rpy_rad[1];
  m.tcp_yaw_rad = s.tcp_rpy_rad[2];
  m.njoints = static_cast<int32_t>(s.joints.size());
  m.joint_positions = s.joints;
  m.config_shoulder = s.shoulder;
  m.config_elbow = s.elbow;
  m.config_wrist = s.wrist;
  m.wrist_turns = s.turns;
  m.commanded_speed_m_s = s.speed_m_s;
  m.speed_override = s.override;
  m.motion_state = static_cast<int8_t>(s.motion);
  m.last_ack_seq = last_ack_seq;
  return m;
}

ssm::robot_circles_t to_lcm(const std::vector<core::RobotCircle>& circles, const core::robot_line::State& s,
                            core::TimeUs utime) {
  ssm::robot_circles_t m{};
  m.utime = utime;
  m.commanded_speed_m_s = s.speed_m_s;
  m.speed_override = s.override;
  m.motion_state = static_cast<int8_t>(s.motion);
  m.ncircles = static_cast<int32_t>(circles.size());
  for (const auto& c : circles) {
    ssm::robot_circle_t out;
    out.name = c.name;
    out.x_m = c.centre.x_m;
    out.y_m = c.centre.y_m;
    out.vx_m_s = c.velocity.vx_m_s;
    out.vy_m_s = c.velocity.vy_m_s;
    out.radius_m = c.radius_m;
    m.circles.push_back(std::move(out));
  }
  return m;
}

}  // namespace ssm::robot_bridge
