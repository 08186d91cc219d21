#pragma once
// What the bridge commands the robot, from the SSM_COMMAND messages it
// receives (SPEC sections 6 and 13). Pure: time is an argument.
//
// Rules:
// - The monitor's command (RESUME, SLOW limit, STOP) is followed only when it
//   is authenticated: valid HMAC tag, configured sender, inside the time
//   window, sequence number above the last accepted one.
// - Watchdog: no authenticated monitor command for longer than the timeout
//   (measured at arrival, since hosts' clocks differ) means STOP. At start-up,
//   and after require_fresh_command() (reconnect), STOP until the next one.
// - Anyone may restrict: a STOP, or a SLOW below the limit in force, from any
//   sender, signed or not, is obeyed as a restriction that holds for
//   restriction_hold after that sender's last such message. A restriction
//   cannot be lifted early by anyone: it expires.
// - RESUME, or a SLOW that would not restrict, from anything but an
//   authenticated monitor command is rejected and reported.
// - A SLOW with a NaN or non-positive limit is treated as STOP.
// The command in force is the most restrictive of the monitor's (or the
// watchdog's STOP) and every active restriction.
#include <limits>
#include <map>
#include <optional>
#include <string>

#include "ssm/core/command_auth.hpp"
#include "ssm/core/time.hpp"

namespace ssm::core {

struct RobotCommand {
  enum class Source { kStartup, kWatchdog, kMonitor, kRestriction };
  CommandOp op = CommandOp::kStop;
  double limit_m_s = 0.0;  // kSlow only
  Source source = Source::kStartup;
  std::string reason;
  // Same motion for the robot (op and, for SLOW, limit); reasons may differ.
  bool same_motion(const RobotCommand& o) const {
    return op == o.op && (op != CommandOp::kSlow || limit_m_s == o.limit_m_s);
  }
};
const char* to_string(CommandOp op);
const char* to_string(RobotCommand::Source s);

struct GateParams {
  std::string monitor_sender;
  DurationUs command_timeout_us = 100'000;
  DurationUs restriction_hold_us = 1'000'000;
};

enum class GateVerdict {
  kAccepted,      // authenticated monitor command, now the monitor's command
  kRestriction,   // obeyed as a restriction (STOP, or a lower SLOW)
  kRejected,      // ignored; `reason` says why
};

struct GateResult {
  GateVerdict verdict = GateVerdict::kRejected;
  // For kRejected: "unsigned", "bad_tag", "stale", "from_future", "replayed",
  // "not_monitor" (signed RESUME/raise from another sender). For the others
  // the authentication outcome, e.g. "unsigned" for an unsigned STOP.
  std::string reason;
};

class CommandGate {
 public:
  CommandGate(GateParams params, CommandAuthenticator auth);

  GateResult on_command(const CommandFields& c, const std::optional<AuthTag>& tag, TimeUs now_us);

  // The command in force at now_us (now_us not before the last on_command).
  RobotCommand command(TimeUs now_us) const;

  // Forgets the monitor's command: STOP until the next authenticated one.
  void require_fresh_command(std::string why);

  // The earliest time after now_us at which command() may change by itself
  // (watchdog expiry, a restriction running out); nothing if none.
  std::optional<TimeUs> next_change_us(TimeUs now_us) const;

  const GateParams& params() const { return params_; }
  // Arrival of the last authenticated monitor command (for HEALTH).
  std::optional<TimeUs> last_accepted_us() const { return last_accepted_us_; }

 private:
  struct Limit {
    double limit_m_s;  // 0 = STOP, +inf = RESUME
    std::string reason;
  };
  struct Restriction {
    Limit limit;
    TimeUs expires_us;
  };
  static constexpr double kUnlimited = std::numeric_limits<double>::infinity();
  bool monitor_fresh(TimeUs now_us) const;
  static Limit limit_of(const CommandFields& c, const std::string& prefix);

  GateParams params_;
  CommandAuthenticator auth_;
  std::optional<Limit> monitor_;     // last authenticated monitor command
  TimeUs monitor_arrival_us_ = 0;
  std::optional<TimeUs> last_accepted_us_;
  std::string startup_reason_;
  std::map<std::string, Restriction> restrictions_;  // by sender
};

}  // namespace ssm::core
