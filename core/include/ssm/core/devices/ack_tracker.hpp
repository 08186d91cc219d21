#pragma once
// Bookkeeping of the controller's ACKs for the bridge's lines (PROTOCOL.md):
// every line (heartbeat or command) is acknowledged by seq. An ACK that has
// not come within the timeout is "missing"; if it comes later it is "late";
// an ACK for a seq that was never sent (or acknowledged twice) is "unknown".
// Pure: time is an argument. Bounded: lines that are long overdue are forgotten.
#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <vector>

#include "ssm/core/devices/robot_line.hpp"
#include "ssm/core/base/time.hpp"

namespace ssm::core::inline devices {

class AckTracker {
 public:
  explicit AckTracker(DurationUs timeout_us) : timeout_us_(timeout_us) {}

  void sent(std::int64_t seq, robot_line::BridgeOp op, TimeUs now_us);

  enum class Result { kOnTime, kLate, kUnknown };
  struct Outcome {
    Result result = Result::kUnknown;
    robot_line::BridgeOp op = robot_line::BridgeOp::kHeartbeat;  // the acknowledged line's
    DurationUs latency_us = 0;
  };
  Outcome acked(std::int64_t seq, TimeUs now_us);

  struct Overdue {
    std::int64_t seq;
    robot_line::BridgeOp op;
  };
  // Lines whose ACK is now missing (each reported once).
  std::vector<Overdue> expire(TimeUs now_us);

  // When the oldest pending line becomes overdue.
  std::optional<TimeUs> next_deadline_us() const;
  std::size_t pending() const { return pending_.size(); }
  void reset();

 private:
  struct Pending {
    robot_line::BridgeOp op;
    TimeUs sent_us;
  };
  static constexpr std::size_t kMaxRemembered = 1024;
  DurationUs timeout_us_;
  std::map<std::int64_t, Pending> pending_;  // by seq, oldest first
  std::map<std::int64_t, Pending> overdue_;  // missing so far; a late ACK may still come
};

}  // namespace ssm::core::devices
