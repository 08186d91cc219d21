#pragma once
// The bridge's side of one robot controller link (robot_bridge/PROTOCOL.md)
// without I/O. The process tells it what happened - a connection opened or
// broke, bytes arrived, time passed with a command in force - and carries out
// what it answers: connect, send a line, close, publish a state, make the
// command gate wait for a fresh command, log. Everything the link decides is
// here: the link state (waiting, connecting, awaiting HELLO, ready), HELLO
// gating (no motion before HELLO, STATE dropped before it), heartbeats, the
// controller silence timeout, ACK tracking and re-sending, re-sending after
// the process itself stalled, the override-cap check, a refused STOP, the
// reconnect backoff and the HEALTH level.
//
// Pure: every `now` is the caller's MONOTONIC clock (a wall-clock step must
// neither stretch nor cut a timeout); stamps on the wall clock are the
// caller's business (PublishState carries monotonic time).
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "ssm/core/base/backoff.hpp"
#include "ssm/core/base/clock_offset.hpp"
#include "ssm/core/base/line_splitter.hpp"
#include "ssm/core/base/named_counters.hpp"
#include "ssm/core/base/time.hpp"
#include "ssm/core/devices/ack_tracker.hpp"
#include "ssm/core/devices/robot_line.hpp"
#include "ssm/core/safety/command_gate.hpp"

namespace ssm::core::inline devices {

struct ControllerSessionConfig {
  std::string controller;      // "host:port", for messages only
  std::string monitor_sender;  // whose command lets the robot move, for messages only
  std::string robot_name;  // the robot model's
  int njoints = 0;         // the robot model's joint count
  DurationUs heartbeat_period_us = 50'000;
  DurationUs ack_timeout_us = 100'000;
  // No valid controller line for this long -> disconnect; also the connect timeout.
  DurationUs controller_timeout_us = 500'000;
  DurationUs reconnect_min_us = 100'000;
  DurationUs reconnect_max_us = 2'000'000;
};

class ControllerSession {
 public:
  enum class Link { kWaiting, kConnecting, kAwaitingHello, kReady };

  // ---- what the caller must do, in order
  struct Connect {};  // start connecting; answer on_connected or on_disconnected
  struct SendLine {   // write `text`; on failure answer on_disconnected
    robot_line::BridgeLine line;
    std::string text;  // robot_line::format(line)
  };
  struct Disconnect {  // close the connection (the session is already waiting)
    std::string reason;
  };
  struct PublishState {  // a whole, valid STATE: ROBOT_STATE and ROBOT_CIRCLES
    robot_line::State state;
    TimeUs sampled_mono_us = 0;  // the controller's sample time mapped onto the monotonic clock
    TimeUs controller_us = 0;    // its own clock, in µs
    std::int64_t last_ack_seq = -1;
  };
  struct RequireFreshCommand {  // new connection: STOP until the monitor's next command
    std::string reason;
  };
  enum class LogLevel { kInfo, kWarn, kError };
  struct Log {
    LogLevel level = LogLevel::kInfo;
    std::string key;  // rate-limit key (at most one line per key a second); empty: always
    std::string text;
  };
  using Action = std::variant<Connect, SendLine, Disconnect, PublishState, RequireFreshCommand, Log>;
  using Actions = std::vector<Action>;
  // HEALTH counter name -> count (only names counted at least once).
  using Counters = NamedCounters;

  explicit ControllerSession(ControllerSessionConfig config);

  // ---- inputs
  // Timers (connect when due, connect timeout, controller silence, ACK
  // timeouts, stall re-send, heartbeat) and `command`, the gate's command in
  // force at now: sent when it changes (STOP only before HELLO). Call it
  // after every other input and whenever the command may have changed.
  Actions tick(TimeUs now, const RobotCommand& command);
  // The connection (asked for by Connect) is open.
  Actions on_connected(TimeUs now);
  // The connection attempt failed or the open connection broke.
  Actions on_disconnected(const std::string& reason, TimeUs now);
  // Bytes read from the connection: split into lines (over-long ones counted).
  Actions on_bytes(std::string_view bytes, TimeUs now);
  // One controller line, with or without its terminator.
  Actions on_line(std::string_view line, TimeUs now);

  // The earliest time a timer of the session is due (the caller's poll timeout).
  std::optional<TimeUs> next_deadline_us() const;

  // ---- state (HEALTH, tests)
  Link link() const { return link_; }
  const std::string& link_status() const { return link_status_; }
  // Non-empty while the controller is at fault (wrong joint count, refused STOP).
  const std::string& controller_error() const { return controller_error_; }
  // The last command tick() was given, and the last one sent on this connection.
  const RobotCommand& command() const { return command_; }
  const std::optional<RobotCommand>& sent_command() const { return sent_; }
  std::optional<TimeUs> last_state_mono() const { return last_state_mono_; }
  // Controller clock -> monotonic clock, once a STATE came.
  std::optional<DurationUs> controller_offset_us() const;
  std::optional<DurationUs> last_ack_latency_us() const { return last_ack_latency_us_; }
  std::size_t acks_pending() const { return acks_.pending(); }
  // The delay before the next attempt if the current one fails.
  DurationUs reconnect_delay_us() const { return backoff_.current_us(); }
  const Counters& counters() const { return counters_; }
  std::uint64_t counter(std::string_view name) const { return counters_.get(name); }
  const ControllerSessionConfig& config() const { return cfg_; }

 private:
  void handle_line(std::string_view line, TimeUs now);
  void on_hello(const robot_line::Hello& h, TimeUs now);
  void on_state(const robot_line::State& s, TimeUs now);
  void on_ack(const robot_line::Ack& a, TimeUs now);
  void update_command(TimeUs now, const RobotCommand& desired, bool force);
  void send_command(const RobotCommand& c, TimeUs now);
  void send_line(robot_line::BridgeOp op, double limit_m_s, TimeUs now);
  void disconnect(const std::string& why, TimeUs now);
  void count(std::string_view name, std::uint64_t n = 1) { counters_.add(name, n); }
  void log(LogLevel level, std::string key, std::string text);
  bool connected() const { return link_ == Link::kAwaitingHello || link_ == Link::kReady; }
  Actions take() { return std::exchange(out_, {}); }

  ControllerSessionConfig cfg_;
  Actions out_;  // of the input being handled
  Counters counters_;
  Backoff backoff_;
  AckTracker acks_;
  ClockOffsetEstimator controller_clock_;
  LineSplitter splitter_{robot_line::kMaxLineBytes};

  Link link_ = Link::kWaiting;
  std::string link_status_ = "not connected yet";
  std::string controller_error_;
  TimeUs next_connect_mono_ = 0;  // connect at the first tick
  TimeUs connect_started_mono_ = 0;
  TimeUs last_rx_mono_ = 0;       // last valid controller line
  TimeUs next_heartbeat_mono_ = 0;
  TimeUs last_sent_mono_ = 0;     // last line sent on this connection
  std::int64_t seq_ = 0;          // last bridge line seq on this connection
  std::int64_t command_seq_ = -1; // seq of the last command line
  std::int64_t last_ack_seq_ = -1;
  std::optional<std::int64_t> last_state_seq_;
  std::optional<TimeUs> last_state_mono_;
  std::optional<DurationUs> last_ack_latency_us_;
  int clock_resets_seen_ = 0;

  RobotCommand command_;                   // the last one tick() was given
  std::optional<RobotCommand> sent_;       // last sent on this connection
  std::optional<RobotCommand> acked_;      // sent_ once the controller said OK
};

const char* to_string(ControllerSession::Link l);
// "RESUME (why)", "SLOW 0.250000 m/s (why)": log lines and HEALTH text.
std::string describe(const RobotCommand& c);

// The bridge's HEALTH level and text: ERROR while the link is not ready or
// the controller is at fault; WARN while the monitor's clock is off
// (`clock_skew`, the command input's description of it) or the robot is
// stopped by start-up or the watchdog; OK otherwise.
enum class HealthLevel { kOk, kWarn, kError };
struct HealthVerdict {
  HealthLevel level = HealthLevel::kError;
  std::string text;
};
HealthVerdict controller_health(const ControllerSession& session, const RobotCommand& command,
                                const std::optional<std::string>& clock_skew);

}  // namespace ssm::core::devices
