#include "robot_server.hpp"

#include <poll.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cmath>

namespace ssm::sim {

namespace ctl = core::controller;

RobotServer::RobotServer(const core::RobotScenario& robot, const std::string& bind_address, double t0_s)
    : robot_(robot), motion_(robot.program, robot.dynamics, t0_s) {
  listen_fd_ = listen_tcp(bind_address, robot.port);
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

RobotServer::~RobotServer() {
  if (listen_fd_ >= 0) ::close(listen_fd_);
}

TcpState RobotServer::tcp() const {
  return {motion_.tcp(), tcp_z_m_, motion_.velocity(), motion_.speed_m_s(), motion_.motion_state()};
}

void RobotServer::drop_connection(double t_s, const char* why) {
  spdlog::warn("robot controller: bridge connection lost ({}): stopping", why);
  peer_.reset();
  motion_.stop(t_s);
}

void RobotServer::update(double t_s) {
  if (peer_ && !peer_->open()) drop_connection(t_s, "closed");
  if (peer_ && !watchdog_tripped_ && t_s - last_rx_s_ > robot_.watchdog_s) {
    // The stop takes effect when the watchdog expired, not when we noticed.
    const double expiry = last_rx_s_ + robot_.watchdog_s;
    motion_.stop(std::max(expiry, motion_.time_s()));
    watchdog_tripped_ = true;
    ++stats_.watchdog_stops;
    spdlog::warn("robot controller: no bridge line for {} s: watchdog stop", robot_.watchdog_s);
  }
  motion_.advance_to(t_s);
  if (!peer_) return;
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
    peer_->send(ctl::format_state(s));
    ++stats_.states_sent;
    next_state_s_ += kStatePeriod_s;
    if (next_state_s_ < t_s) next_state_s_ = t_s + kStatePeriod_s;  // after a stall, do not burst
  }
}

void RobotServer::service(double t_s) {
  for (int fd; (fd = accept_peer(listen_fd_)) >= 0;) {
    if (connected()) {
      ::close(fd);  // one bridge at a time
      ++stats_.refused;
      spdlog::warn("robot controller: refused a second connection");
      continue;
    }
    peer_ = std::make_unique<Peer>(fd);
    splitter_ = {};
    state_seq_ = 0;
    last_rx_s_ = t_s;
    watchdog_tripped_ = false;
    next_state_s_ = t_s;
    motion_.stop(t_s);  // stopped until the first SLOW or RESUME
    ++stats_.connections;
    peer_->send(ctl::format_hello(robot_.model.name, robot_.model.dof()));
    spdlog::info("robot controller: bridge connected");
  }
  if (!peer_) return;
  const auto data = peer_->read_available();
  if (data) {
    splitter_.feed(*data);
    bool too_long = false;
    while (const auto line = splitter_.next(too_long)) on_line(*line, too_long, t_s);
  }
  if (peer_ && !peer_->open()) drop_connection(t_s, "closed by the bridge");
}

void RobotServer::on_line(const std::string& line, bool too_long, double t_s) {
  if (!peer_) return;
  ++stats_.lines;
  if (too_long) {
    ++stats_.line_errors;
    return;  // its seq cannot be trusted: ignored
  }
  const auto parsed = ctl::parse_bridge_line(line);
  if (const auto* e = std::get_if<ctl::LineError>(&parsed)) {
    ++stats_.line_errors;
    spdlog::warn("robot controller: bad bridge line '{}': {}", line.substr(0, 60), e->why);
    if (e->seq) peer_->send(ctl::format_ack(*e->seq, false, e->why));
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
  peer_->send(ctl::format_ack(cmd.seq, true));
}

void RobotServer::add_poll_fds(std::vector<pollfd>& fds) const {
  fds.push_back({listen_fd_, POLLIN, 0});
  if (peer_ && peer_->open())
    fds.push_back({peer_->fd(), static_cast<short>(POLLIN | (peer_->wants_write() ? POLLOUT : 0)), 0});
}

double RobotServer::next_event_s() const {
  if (!peer_) return 1e18;
  return std::min(next_state_s_, watchdog_tripped_ ? 1e18 : last_rx_s_ + robot_.watchdog_s);
}

}  // namespace ssm::sim
