#pragma once
// The bridge's side of a Universal Robots controller without I/O: an RTDE
// connection (state in, speed slider out) and a dashboard server connection
// (pause, play). The process tells it what happened on either connection -
// opened, broke, bytes arrived - and time passing with the gate's command in
// force; it answers with actions: connect, send, close, publish a state, make
// the gate wait for a fresh command, log. docs/robots/ur_rtde.md describes
// the behaviour; robot_bridge/README.md the keys.
//
// Commands: SLOW limit -> slider = clamp(limit / programmed TCP speed,
// min_slider, 1); STOP -> slider min_slider (never 0: 0 followed by a
// non-zero value raises a protective stop) and dashboard `pause`; RESUME ->
// dashboard `play` (only if this session paused the program), then the slider
// back to 1 (or the SLOW fraction).
//
// Faults keep the robot stopped (slider at minimum, program paused) and are
// named in fault(): a link down, the speed slider owned by another RTDE client
// (IN_USE), a setup refused, a dashboard refusal (not in remote control, failed
// to execute), a safety stop in safety_status_bits, data older than the
// timeout, NaN in the data, the arm still playing at speed after STOP beyond
// the reaction budget, the robot model not matching the arm. Data faults
// (NaN, model mismatch, moving after STOP) latch until the RTDE connection is
// re-established.
//
// Pure: every `now` is the caller's MONOTONIC clock.
#include <cstdint>
#include <deque>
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
#include "ssm/core/cell/robot_model.hpp"
#include "ssm/core/devices/controller_session.hpp"  // HealthVerdict, describe()
#include "ssm/core/devices/robot_line.hpp"
#include "ssm/core/devices/rtde.hpp"
#include "ssm/core/devices/ur_dashboard.hpp"
#include "ssm/core/devices/ur_rtde_state.hpp"
#include "ssm/core/safety/command_gate.hpp"

namespace ssm::core::inline devices {

struct UrSessionConfig {
  std::string rtde_endpoint = "rtde";            // "host:port", for messages only
  std::string dashboard_endpoint = "dashboard";  // "host:port", for messages only
  RobotModel model;                              // 6 joints; its base pose and tcp offset
  double frequency_hz = 500.0;                   // RTDE output rate: 125 (CB3) or 500 (e-Series)
  double programmed_speed_m_s = 0.0;             // the program's TCP speed at slider 1 (> 0)
  double min_slider_fraction = 0.01;             // STOP's slider value (> 0)
  // The slider is written again, unchanged, this often (0: only on change):
  // a program that guards its slider input with rtde_set_watchdog pauses when
  // no input comes for its period, even while the command stays the same.
  DurationUs slider_refresh_us = 0;
  DurationUs data_timeout_us = 100'000;          // no data package for this long -> link lost
  DurationUs connect_timeout_us = 1'000'000;     // connect and RTDE handshake
  DurationUs dashboard_timeout_us = 1'000'000;   // welcome line, each reply
  DurationUs stop_reaction_us = 500'000;         // STOP in force this long and still playing at speed -> fault
  double model_position_tolerance_m = 0.01;      // |FK(q) - actual_TCP_pose|
  double model_speed_tolerance_m_s = 0.05;       // |J(q) qd - actual_TCP_speed|
  DurationUs reconnect_min_us = 100'000;
  DurationUs reconnect_max_us = 2'000'000;
};

// The slider fraction a command asks for (STOP: min_fraction).
double slider_fraction_for(const RobotCommand& c, double programmed_speed_m_s, double min_fraction);

class UrSession {
 public:
  enum class Conn { kRtde, kDashboard };
  enum class Link { kWaiting, kConnecting, kHandshake, kReady };

  // ---- what the caller must do, in order
  struct Connect { Conn conn; };  // start connecting; answer on_connected or on_disconnected
  struct Send {                   // write `bytes`; on failure answer on_disconnected
    Conn conn;
    std::string bytes;
    std::string what;  // for logs: "pause", "slider 0.250"
  };
  struct Close {  // close the connection (the session already counts it down)
    Conn conn;
    std::string reason;
  };
  struct PublishState {  // a valid data package: ROBOT_STATE and ROBOT_CIRCLES
    ur::ArmState arm;
    robot_line::State state;     // the same in the bridge's common terms, robot frame
    TimeUs sampled_mono_us = 0;  // the sample's time on the monotonic clock
    TimeUs controller_us = 0;
    std::string fault;           // fault() at this sample
  };
  struct RequireFreshCommand { std::string reason; };
  using LogLevel = ControllerSession::LogLevel;  // one log vocabulary for both backends
  struct Log {
    LogLevel level = LogLevel::kInfo;
    std::string key;  // rate-limit key; empty: always
    std::string text;
  };
  using Action = std::variant<Connect, Send, Close, PublishState, RequireFreshCommand, Log>;
  using Actions = std::vector<Action>;
  using Counters = NamedCounters;

  explicit UrSession(UrSessionConfig config);

  // ---- inputs
  // Timers and `command`, the gate's command in force. Call after every other input.
  Actions tick(TimeUs now, const RobotCommand& command);
  Actions on_connected(Conn c, TimeUs now);
  Actions on_disconnected(Conn c, const std::string& reason, TimeUs now);
  Actions on_bytes(Conn c, std::string_view bytes, TimeUs now);

  std::optional<TimeUs> next_deadline_us() const;

  // ---- state (HEALTH, tests)
  Link link(Conn c) const { return c == Conn::kRtde ? rtde_.link : dash_.link; }
  bool ready() const { return rtde_.link == Link::kReady && dash_.link == Link::kReady; }
  // Why the robot is kept stopped; empty when nothing is at fault.
  const std::string& fault() const { return fault_; }
  const RobotCommand& command() const { return command_; }
  std::optional<double> sent_slider() const { return sent_slider_; }
  bool paused_by_us() const { return paused_by_us_; }
  std::optional<TimeUs> last_state_mono() const { return last_data_mono_; }
  const std::optional<ur::ArmState>& last_arm() const { return last_arm_; }
  const std::optional<rtde::UrcontrolVersion>& controller_version() const { return version_; }
  // Largest |FK - reported| and |J qd - reported| of the last sample, m and m/s.
  double model_position_error_m() const { return model_pos_err_m_; }
  double model_speed_error_m_s() const { return model_speed_err_m_s_; }
  const Counters& counters() const { return counters_; }
  std::uint64_t counter(std::string_view name) const { return counters_.get(name); }
  const UrSessionConfig& config() const { return cfg_; }

 private:
  struct Connection {
    Link link = Link::kWaiting;
    TimeUs next_connect_mono = 0;
    TimeUs started_mono = 0;  // connect or handshake start
    Backoff backoff{100'000, 2'000'000};  // replaced from the config
    std::string status = "not connected yet";
  };
  enum class Handshake { kVersion, kControlVersion, kOutputs, kInputs, kStart };

  void on_rtde_frame(const rtde::Frame& f, TimeUs now);
  void on_data(const rtde::DataPackage& d, TimeUs now);
  void on_dashboard_line(std::string_view line, TimeUs now);
  void rtde_send(const rtde::ToController& p, std::string what);
  void dash_send(ur_dashboard::Command c, TimeUs now);
  void lose(Conn c, const std::string& why, TimeUs now);
  void apply(TimeUs now);
  void latch(std::string why);
  void recompute_fault(TimeUs now);
  bool check_sample(const ur::ArmState& s);
  void count(std::string_view name, std::uint64_t n = 1) { counters_.add(name, n); }
  void log(LogLevel level, std::string key, std::string text);
  Connection& conn(Conn c) { return c == Conn::kRtde ? rtde_ : dash_; }
  Actions take() { return std::exchange(out_, {}); }

  UrSessionConfig cfg_;
  Actions out_;
  Counters counters_;
  Connection rtde_, dash_;
  rtde::Framer framer_;
  LineSplitter lines_{ur_dashboard::kMaxLineBytes};
  ClockOffsetEstimator controller_clock_;

  // RTDE
  Handshake handshake_ = Handshake::kVersion;
  std::optional<rtde::UrcontrolVersion> version_;
  rtde::Recipe outputs_, inputs_;
  std::optional<TimeUs> last_data_mono_;
  std::optional<ur::ArmState> last_arm_;
  std::optional<double> sent_slider_;
  TimeUs sent_slider_mono_ = 0;                 // when sent_slider_ was written
  std::int64_t seq_ = 0;
  std::string setup_fault_;  // IN_USE, NOT_FOUND, refused version: until the next handshake
  std::string data_fault_;   // NaN, model mismatch, moving after STOP: latched until RTDE reconnects
  std::string safety_fault_; // safety_status_bits
  double model_pos_err_m_ = 0.0, model_speed_err_m_s_ = 0.0;

  // dashboard
  bool welcomed_ = false;
  std::optional<ur_dashboard::Command> in_flight_;
  TimeUs in_flight_since_mono_ = 0;
  std::string dash_fault_;  // a refusal: until a later command succeeds
  bool paused_by_us_ = false;
  bool pause_wanted_ = false;  // STOP in force: the program must be paused

  RobotCommand command_;
  std::optional<TimeUs> stop_since_mono_;  // STOP (or a fault) in force since
  std::string fault_;
};

const char* to_string(UrSession::Link l);
const char* to_string(UrSession::Conn c);

// HEALTH level and text: ERROR while a fault is named (a link not ready is
// one); WARN while the monitor's clock is off or the robot is stopped by
// start-up or the watchdog; OK otherwise.
HealthVerdict ur_health(const UrSession& s, const RobotCommand& command, const std::optional<std::string>& clock_skew);

}  // namespace ssm::core::devices
