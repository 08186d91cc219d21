#pragma once
// The CONTROLLER side of robot_bridge/PROTOCOL.md (version 1), as the
// simulator speaks it: parses bridge lines (HB, STOP, SLOW, RESUME) and
// formats HELLO, STATE and ACK lines. Pure: text in, text out.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace ssm::core::inline devices::controller {

inline constexpr std::size_t kMaxLineBytes = 1024;  // including the terminator

enum class BridgeOp { kHeartbeat, kStop, kSlow, kResume };

struct BridgeLine {
  BridgeOp op = BridgeOp::kHeartbeat;
  std::int64_t seq = 0;
  double limit_m_s = 0.0;  // SLOW only
};

struct LineError {
  std::optional<std::int64_t> seq;  // when it could be read: answer ACK <seq> ERR <why>
  std::string why;
};

// Parses one line without its terminator (a trailing '\r' is ignored).
std::variant<BridgeLine, LineError> parse_bridge_line(std::string_view line);

struct StateLine {
  std::int64_t seq = 0;
  double time_s = 0.0;
  double x = 0, y = 0, z = 0, roll = 0, pitch = 0, yaw = 0;
  std::vector<double> joints;
  int shoulder = 0, elbow = 0, wrist = 0, turns = 0;
  double speed_m_s = 0.0;
  double override_value = 0.0;
  std::string motion = "PAUSED";  // RUNNING, SLOW or PAUSED
};

std::string format_hello(std::string_view robot_name, int njoints);  // with '\n'
std::string format_state(const StateLine& s);                        // with '\n'
std::string format_ack(std::int64_t seq, bool ok, std::string_view why = {});

// Splits a byte stream into lines; a line longer than kMaxLineBytes is
// dropped whole (reported once through next() as an over-long error).
class LineSplitter {
 public:
  void feed(std::string_view bytes);
  // Next complete line (without '\n'); `too_long` is set for a dropped line.
  std::optional<std::string> next(bool& too_long);

 private:
  std::string current_;
  bool overflow_ = false;
  std::vector<std::pair<std::string, bool>> ready_;
  std::size_t pos_ = 0;
};

}  // namespace ssm::core::devices::controller
