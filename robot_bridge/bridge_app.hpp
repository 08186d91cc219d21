#pragma once
// The robot_bridge process logic: the controller connection (PROTOCOL.md),
// SSM_COMMAND (verified by a SignedInput) through the command gate to the
// controller, signed ROBOT_STATE and ROBOT_CIRCLES from every valid STATE
// line, HEALTH. Time comes from the Clock: every interval (watchdog,
// heartbeat, ACK and controller timeouts, backoff, holds, log rate limits,
// HEALTH period) on its monotonic clock, the stamps of published messages on
// its wall clock. All decisions are in core/ (CommandGate, AckTracker,
// RobotCircleTracker).
#include <lcm/lcm-cpp.hpp>

#include <map>
#include <optional>
#include <string>

#include "robot_bridge/bridge_config.hpp"
#include "robot_bridge/tcp_link.hpp"
#include "ssm/common/clock.hpp"
#include "ssm/common/health.hpp"
#include "ssm/common/signed_channel.hpp"
#include "ssm/core/devices/ack_tracker.hpp"
#include "ssm/core/base/clock_offset.hpp"
#include "ssm/core/safety/command_gate.hpp"
#include "ssm/core/base/line_splitter.hpp"
#include "ssm/core/cell/robot_circles.hpp"
#include "ssm/core/devices/robot_line.hpp"

namespace ssm::robot_bridge {

class BridgeApp {
 public:
  BridgeApp(lcm::LCM& lcm, const common::Clock& clock, BridgeConfig config);
  BridgeApp(const BridgeApp&) = delete;
  BridgeApp& operator=(const BridgeApp&) = delete;

  // Waits up to max_wait_ms (less when a timer is due) for LCM messages or
  // controller bytes, handles them, then runs the timers. The main loop.
  void spin_once(int max_wait_ms);
  // Runs the timers at the clock's monotonic time: (re)connect, heartbeat,
  // watchdog, ACK timeouts, controller silence, HEALTH.
  void tick();

  enum class Link { kWaiting, kConnecting, kAwaitingHello, kReady };
  Link link() const { return link_; }
  // The command in force (from the gate) and the last one sent on this connection.
  const core::RobotCommand& command() const { return command_; }
  const std::optional<core::RobotCommand>& sent_command() const { return sent_; }
  common::HealthReporter& health() { return health_; }
  const BridgeConfig& config() const { return cfg_; }
  const common::SignedInput& command_input() const { return command_in_; }

 private:
  using TimeUs = core::TimeUs;
  // Every `now` below is the monotonic clock's (Clock::now_mono); wall-clock
  // stamps are read where a message is stamped.
  void on_command_message(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
  void handle_link_io(short revents, TimeUs now);
  void on_line(const std::string& line, TimeUs now);
  void on_hello(const core::robot_line::Hello& h, TimeUs now);
  void on_state(const core::robot_line::State& s, TimeUs now);
  void on_ack(const core::robot_line::Ack& a, TimeUs now);
  void try_connect(TimeUs now);
  void on_connected(TimeUs now);
  void disconnect(const std::string& why, TimeUs now);
  bool send_line(core::robot_line::BridgeOp op, double limit_m_s, TimeUs now);
  // Re-evaluates the command in force and sends it when it changed (or force).
  void update_command(TimeUs now, bool force = false);
  void update_health(TimeUs now);
  int wait_ms(TimeUs now, int max_wait_ms) const;
  // Logs at most once per second per key (an attacker must not flood the log).
  bool log_allowed(const std::string& key, TimeUs now);

  lcm::LCM& lcm_;
  const common::Clock& clock_;
  BridgeConfig cfg_;
  common::HealthReporter health_;
  common::SignedInput command_in_;
  common::MessageSigner signer_;
  core::CommandGate gate_;
  core::RobotCircleTracker circles_;
  core::AckTracker acks_;
  core::ClockOffsetEstimator controller_clock_;
  core::DurationUs epoch_minus_mono_us_ = 0;  // wall minus monotonic clock at the last STATE
  core::LineSplitter splitter_{core::robot_line::kMaxLineBytes};
  TcpLink tcp_;

  Link link_ = Link::kWaiting;
  std::string link_status_ = "not connected yet";
  TimeUs next_connect_mono_ = 0;
  core::DurationUs backoff_us_;
  TimeUs connect_started_mono_ = 0;
  TimeUs last_rx_mono_ = 0;
  TimeUs next_heartbeat_mono_ = 0;
  TimeUs last_sent_mono_ = 0;             // last line sent on this connection
  std::int64_t seq_ = 0;                  // last bridge line seq on this connection
  std::int64_t command_seq_ = -1;         // seq of the last command line
  std::int64_t last_ack_seq_ = -1;
  std::optional<std::int64_t> last_state_seq_;
  std::optional<TimeUs> last_state_mono_;
  int clock_resets_seen_ = 0;

  core::RobotCommand command_;                 // in force (gate output)
  std::optional<core::RobotCommand> sent_;     // last sent on this connection
  std::optional<core::RobotCommand> acked_;    // sent_ once the controller said OK
  core::RobotCommand::Source last_source_ = core::RobotCommand::Source::kStartup;
  std::string controller_error_;               // e.g. the controller refused a STOP
  std::map<std::string, TimeUs> last_log_mono_;
};

const char* to_string(BridgeApp::Link l);

}  // namespace ssm::robot_bridge
