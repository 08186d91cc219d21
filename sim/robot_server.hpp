#pragma once
// The simulated robot controller: the CONTROLLER side of
// robot_bridge/PROTOCOL.md on one TCP port (one bridge at a time), driving a
// core::ShuttleMotion. Stops on STOP, on its watchdog and on disconnect.
#include <poll.h>

#include <cstdint>
#include <string>
#include <vector>

#include "ssm/common/tcp.hpp"
#include "ssm/core/sim/robot_motion.hpp"
#include "ssm/core/sim/scenario.hpp"
#include "ssm/core/devices/sim_controller_protocol.hpp"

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
  // A bridge further behind than this is dropped (a stalled bridge never stalls the world).
  static constexpr std::size_t kMaxQueuedBytes = 4 * 1024 * 1024;

  RobotServer(const core::RobotScenario& robot, const std::string& bind_address, double t0_s);

  // Advances the motion to t_s, applies the watchdog, sends STATE when due.
  void update(double t_s);
  // Accepts the bridge and reads its lines (commands act at t_s).
  void service(double t_s);
  void add_poll_fds(std::vector<pollfd>& fds) const;
  double next_event_s() const;

  TcpState tcp() const;
  bool connected() const { return bridge_.is_open(); }
  const RobotStats& stats() const { return stats_; }

 private:
  void on_line(const std::string& line, bool too_long, double t_s);
  void drop_connection(double t_s, const std::string& why);
  void send(std::string_view line);

  const core::RobotScenario& robot_;
  core::ShuttleMotion motion_;
  common::TcpListener listener_;
  common::TcpConnection bridge_;
  bool session_ = false;   // a bridge connected and not dropped yet (its close is handled once)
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
