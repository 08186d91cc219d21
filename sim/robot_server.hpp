#pragma once
// The simulated robot controller: the CONTROLLER side of
// robot_bridge/PROTOCOL.md on one TCP port (one bridge at a time), driving a
// core::ShuttleMotion. Stops on STOP, on its watchdog and on disconnect.
#include <poll.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "ssm/core/sim/robot_motion.hpp"
#include "ssm/core/sim/scenario.hpp"
#include "ssm/core/devices/sim_controller_protocol.hpp"
#include "tcp_endpoint.hpp"

namespace ssm::sim {

struct RobotStats {
  std::uint64_t connections = 0;
  std::uint64_t refused = 0;
  std::uint64_t lines = 0;
  std::uint64_t line_errors = 0;
  std::uint64_t watchdog_stops = 0;
  std::uint64_t states_sent = 0;
};

struct TcpState {
  core::Point2 xy;
  double z_m = 0.0;
  core::Velocity2 velocity;
  double speed_m_s = 0.0;
  core::MotionState motion = core::MotionState::kPaused;
};

class RobotServer {
 public:
  static constexpr double kStatePeriod_s = 0.008;

  RobotServer(const core::RobotScenario& robot, const std::string& bind_address, double t0_s);
  ~RobotServer();

  // Advances the motion to t_s, applies the watchdog, sends STATE when due.
  void update(double t_s);
  // Accepts the bridge and reads its lines (commands act at t_s).
  void service(double t_s);
  void add_poll_fds(std::vector<pollfd>& fds) const;
  double next_event_s() const;

  TcpState tcp() const;
  bool connected() const { return peer_ && peer_->open(); }
  const RobotStats& stats() const { return stats_; }

 private:
  void on_line(const std::string& line, bool too_long, double t_s);
  void drop_connection(double t_s, const char* why);

  const core::RobotScenario& robot_;
  core::ShuttleMotion motion_;
  int listen_fd_ = -1;
  std::unique_ptr<Peer> peer_;
  core::controller::LineSplitter splitter_;
  std::int64_t state_seq_ = 0;
  double next_state_s_ = 0.0;
  double last_rx_s_ = 0.0;
  bool watchdog_tripped_ = false;
  double tcp_z_m_ = 0.0;
  double roll_ = 0.0, pitch_ = 0.0, yaw_ = 0.0;
  RobotStats stats_;
};

}  // namespace ssm::sim
