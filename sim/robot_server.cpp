#include "robot_server.hpp"

#include <poll.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <stdexcept>

namespace ssm::sim {

namespace ctl = core::controller;

RobotServer::RobotServer(const core::RobotScenario& robot, const std::string& bind_address, double t0_s)
    : robot_(robot), motion_(robot.program, robot.dynamics, t0_s) {
  if (const auto st = listener_.listen(bind_address, robot.port); !st.ok()) throw std::runtime_error(st.error);
  // The shuttle moves the rail only: z and orientation are those of the home posture.
  const auto q = core::rail_joints_for_tcp_x(robot.model, robot.program.from.x_m);
  if (q) {
    const auto frames = core::forward_frames(robot.model, *q);
    tcp_z_m_ = core::tcp_position(robot.model, *q).z();
    const Eigen::Matrix3d r = frames.back().linear();
    // Fixed-axis x-y-z: R = Rz(yaw) Ry(pitch) Rx(roll).
    pitch_ = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
    roll_ = std::atan2(r(2, 1), r(2, 2));
    yaw_ = std::atan2(r(1, 0), r(0, 0));
  }
  spdlog::info("robot controller '{}' listening on {}:{} (watchdog {} s)", robot.model.name, bind_address,
               robot.port, robot.watchdog_s);
}

TcpState RobotServer::tcp() const {
  return {motion_.tcp(), tcp_z_m_, motion_.velocity(), motion_.speed_m_s(), motion_.motion_state()};
}

void RobotServer::drop_connection(double t_s, const std::string& why) {
  spdlog::warn("robot controller: bridge connection lost ({}): stopping", why);
  bridge_.close();
  session_ = false;
  motion_.stop(t_s);
}

void RobotServer::send(std::string_view line) {
  // Too far behind (the queue is full): dropped; update() stops the robot.
  if (bridge_.send(line).code == common::TcpStatus::Code::kFull) bridge_.close();
}

void RobotServer::update(double t_s) {
  if (session_ && !bridge_.is_open()) drop_connection(t_s, "closed");
  if (session_ && !watchdog_tripped_ && t_s - last_rx_s_ > robot_.watchdog_s) {
    // The stop takes effect when the watchdog expired, not when we noticed.
    const double expiry = last_rx_s_ + robot_.watchdog_s;
    motion_.stop(std::max(expiry, motion_.time_s()));
    watchdog_tripped_ = true;
    ++stats_.watchdog_stops;
    spdlog::warn("robot controller: no bridge line for {} s: watchdog stop", robot_.watchdog_s);
  }
  motion_.advance_to(t_s);
  if (!session_) return;
  if (t_s >= next_state_s_) {
    ctl::StateLine s;
    s.seq = ++state_seq_;
    s.time_s = t_s;
    const core::Point2 p = motion_.tcp();
    s.x = p.x_m;
    s.y = p.y_m;
    s.z = tcp_z_m_;
    s.roll = roll_;
    s.pitch = pitch_;
    s.yaw = yaw_;
    if (const auto q = core::rail_joints_for_tcp_x(robot_.model, p.x_m)) s.joints.assign(q->data(), q->data() + q->size());
    else s.joints.assign(static_cast<std::size_t>(robot_.model.dof()), 0.0);
    s.shoulder = 1;
    s.elbow = 1;
    s.speed_m_s = motion_.programmed_speed_m_s();
    s.override_value = motion_.override_value();
    switch (motion_.motion_state()) {
      case core::MotionState::kRunning: s.motion = "RUNNING"; break;
      case core::MotionState::kSlow: s.motion = "SLOW"; break;
      case core::MotionState::kPaused: s.motion = "PAUSED"; break;
    }
    send(ctl::format_state(s));
    ++stats_.states_sent;
    next_state_s_ += kStatePeriod_s;
    if (next_state_s_ < t_s) next_state_s_ = t_s + kStatePeriod_s;  // after a stall, do not burst
  }
}

void RobotServer::service(double t_s) {
  for (common::TcpConnection conn; listener_.accept(conn, {kMaxQueuedBytes, false}).ok();) {
    if (connected()) {
      conn.close();  // one bridge at a time
      ++stats_.refused;
      spdlog::warn("robot controller: refused a second connection");
      continue;
    }
    bridge_ = std::move(conn);
    session_ = true;
    splitter_ = {};
    state_seq_ = 0;
    last_rx_s_ = t_s;
    watchdog_tripped_ = false;
    next_state_s_ = t_s;
    motion_.stop(t_s);  // stopped until the first SLOW or RESUME
    ++stats_.connections;
    send(ctl::format_hello(robot_.model.name, robot_.model.dof()));
    spdlog::info("robot controller: bridge connected");
  }
  if (!session_) return;
  bridge_.flush();   // what an earlier send left (POLLOUT); closes on error
  std::string data;
  const common::TcpStatus st = bridge_.read_available(data);
  splitter_.feed(data);   // lines that came before a close still count
  bool too_long = false;
  while (const auto line = splitter_.next(too_long)) on_line(*line, too_long, t_s);
  if (session_ && !bridge_.is_open()) drop_connection(t_s, st.closed() ? st.error : "closed");
}

void RobotServer::on_line(const std::string& line, bool too_long, double t_s) {
  if (!session_) return;
  ++stats_.lines;
  if (too_long) {
    ++stats_.line_errors;
    return;  // its seq cannot be trusted: ignored
  }
  const auto parsed = ctl::parse_bridge_line(line);
  if (const auto* e = std::get_if<ctl::LineError>(&parsed)) {
    ++stats_.line_errors;
    spdlog::warn("robot controller: bad bridge line '{}': {}", line.substr(0, 60), e->why);
    if (e->seq) send(ctl::format_ack(*e->seq, false, e->why));
    return;  // a malformed line neither moves the robot nor feeds the watchdog
  }
  const auto& cmd = std::get<ctl::BridgeLine>(parsed);
  last_rx_s_ = t_s;
  switch (cmd.op) {
    case ctl::BridgeOp::kHeartbeat: break;
    case ctl::BridgeOp::kStop: motion_.stop(t_s); break;
    case ctl::BridgeOp::kSlow: motion_.slow(t_s, cmd.limit_m_s); watchdog_tripped_ = false; break;
    case ctl::BridgeOp::kResume: motion_.resume(t_s); watchdog_tripped_ = false; break;
  }
  send(ctl::format_ack(cmd.seq, true));
}

void RobotServer::add_poll_fds(std::vector<pollfd>& fds) const {
  fds.push_back({listener_.fd(), listener_.poll_events(), 0});
  if (bridge_.is_open()) fds.push_back({bridge_.fd(), bridge_.poll_events(), 0});
}

double RobotServer::next_event_s() const {
  if (!session_) return 1e18;
  return std::min(next_state_s_, watchdog_tripped_ ? 1e18 : last_rx_s_ + robot_.watchdog_s);
}

}  // namespace ssm::sim
