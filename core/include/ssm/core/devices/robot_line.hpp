#pragma once
// The robot controller line protocol (robot_bridge/PROTOCOL.md, version 1) as
// pure functions over text: parse and format every line of both directions.
// The bridge parses controller lines and formats its own; controllers written
// in C++ (the simulator, test fakes) do the opposite with the same code, so
// both ends agree on one grammar.
//
// A parser takes one line with or without its terminator ('\n' or '\r\n') and
// either returns the whole line or an error naming the token that is wrong; it
// never returns part of a line.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace ssm::core::inline devices::robot_line {

inline constexpr int kProtocolVersion = 1;
// A line is at most this many bytes including its terminator ("\n" or "\r\n").
inline constexpr std::size_t kMaxLineBytes = 1024;
// Upper bound for njoints (keeps a line within kMaxLineBytes anyway).
inline constexpr int kMaxJoints = 32;
// |time_s| above this is refused: it could not be converted to microseconds.
inline constexpr double kMaxTimeS = 1e10;

// Same values as robot_state_t.MOTION_*.
enum class Motion : std::int8_t { kRunning = 0, kSlow = 1, kPaused = 2 };
const char* to_keyword(Motion m);

// ---- controller -> bridge ----

struct Hello {
  int version = kProtocolVersion;
  std::string robot_name;
  int njoints = 0;
  friend bool operator==(const Hello&, const Hello&) = default;
};

struct State {
  std::int64_t seq = 0;
  double time_s = 0.0;                   // controller clock
  std::array<double, 3> tcp_xyz_m{};     // robot frame
  std::array<double, 3> tcp_rpy_rad{};   // R = Rz(yaw) Ry(pitch) Rx(roll)
  std::vector<double> joints;            // rad / m
  std::int8_t shoulder = 0, elbow = 0, wrist = 0;  // 0 or 1
  std::int32_t turns = 0;
  double speed_m_s = 0.0;                // programmed TCP speed, >= 0
  double override = 0.0;                 // 0..1
  Motion motion = Motion::kPaused;
  friend bool operator==(const State&, const State&) = default;
};

struct Ack {
  std::int64_t seq = 0;
  bool ok = true;
  std::string text;  // optional reason (after OK/ERR), single-spaced
  friend bool operator==(const Ack&, const Ack&) = default;
};

using ControllerLine = std::variant<Hello, State, Ack>;

// ---- bridge -> controller ----

enum class BridgeOp { kHeartbeat, kStop, kSlow, kResume };
const char* to_keyword(BridgeOp op);

struct BridgeLine {
  BridgeOp op = BridgeOp::kHeartbeat;
  std::int64_t seq = 0;
  double limit_m_s = 0.0;  // SLOW only, > 0
  friend bool operator==(const BridgeLine&, const BridgeLine&) = default;
};

// Either a value or the reason the line was refused.
template <typename T>
struct Parsed {
  std::optional<T> value;
  std::string error;  // empty when value holds
  explicit operator bool() const { return value.has_value(); }
};

Parsed<ControllerLine> parse_controller_line(std::string_view line);
Parsed<BridgeLine> parse_bridge_line(std::string_view line);

// Formatters return the line with its '\n'. Reals are printed in the shortest
// form that reads back to the same double (std::to_chars), so a formatted line
// parses back to an equal value. They do not check ranges or the length limit.
std::string format(const BridgeLine& line);
std::string format(const Hello& hello);
std::string format(const State& state);
std::string format(const Ack& ack);

// Tokens of a line split on runs of spaces (exposed for tests).
std::vector<std::string_view> split_tokens(std::string_view line);
// Number grammar of the protocol: integers -?[0-9]+; reals additionally with a
// fraction and/or exponent. No '+', no hex, no nan/inf, no overflow.
std::optional<std::int64_t> parse_integer(std::string_view token);
std::optional<double> parse_real(std::string_view token);

}  // namespace ssm::core::devices::robot_line
