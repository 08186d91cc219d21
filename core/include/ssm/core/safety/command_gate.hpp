#pragma once
// What the bridge commands the robot, from the SSM_COMMAND messages it
// receives. Pure: time is an argument, always the MONOTONIC arrival time
// (`now_mono`), so that a wall-clock step can neither stretch nor cut the
// watchdog or a restriction's hold.
//
// Rules:
// - The monitor's command (RESUME, SLOW limit, STOP) is followed only when it
//   is authenticated: the caller's channel verifier (core/base/channel_auth.hpp,
//   common::SignedInput) accepted it, i.e. valid HMAC tag, the configured
//   monitor as sender, utime inside the age window, sender_seq above the
//   last accepted one.
// - Watchdog: no authenticated monitor command for longer than the timeout
//   (measured at arrival on the monotonic clock, since hosts' clocks differ)
//   means STOP. At start-up, and after require_fresh_command() (reconnect),
//   STOP until the next one.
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

#include "ssm/core/base/channel_auth.hpp"
#include "ssm/core/safety/command_auth.hpp"
#include "ssm/core/base/time.hpp"

namespace ssm::core::inline safety {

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
  // "accepted" for kAccepted; otherwise the verifier's rejection name
  // (core::to_string(Rejection): "unsigned", "bad_tag", "unknown_sender",
  // "replayed", "out_of_window"), e.g. "unsigned" for an obeyed unsigned STOP.
  std::string reason;
};

class CommandGate {
 public:
  explicit CommandGate(GateParams params);

  // `auth`: the channel verifier's verdict on this message. `now_mono`: its
  // arrival on the monotonic clock (not before the previous call's).
  GateResult on_command(const CommandFields& c, const ChannelVerdict& auth, TimeUs now_mono);

  // The command in force at now_mono (not before the last on_command).
  RobotCommand command(TimeUs now_mono) const;

  // Forgets the monitor's command: STOP until the next authenticated one.
  void require_fresh_command(std::string why);

  // The earliest monotonic time after now_mono at which command() may change
  // by itself (watchdog expiry, a restriction running out); nothing if none.
  std::optional<TimeUs> next_change_us(TimeUs now_mono) const;

  const GateParams& params() const { return params_; }
  // Monotonic arrival of the last authenticated monitor command (for HEALTH).
  std::optional<TimeUs> last_accepted_mono() const { return last_accepted_mono_; }

 private:
  struct Limit {
    double limit_m_s;  // 0 = STOP, +inf = RESUME
    std::string reason;
  };
  struct Restriction {
    Limit limit;
    TimeUs expires_mono;
  };
  static constexpr double kUnlimited = std::numeric_limits<double>::infinity();
  bool monitor_fresh(TimeUs now_mono) const;
  static Limit limit_of(const CommandFields& c, const std::string& prefix);

  GateParams params_;
  std::optional<Limit> monitor_;     // last authenticated monitor command
  TimeUs monitor_arrival_mono_ = 0;
  std::optional<TimeUs> last_accepted_mono_;
  std::string startup_reason_;
  std::map<std::string, Restriction> restrictions_;  // by claimed sender; expiry on the monotonic clock
};

}  // namespace ssm::core::safety
