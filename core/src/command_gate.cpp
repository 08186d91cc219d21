#include "ssm/core/command_gate.hpp"

#include <cmath>

namespace ssm::core {

namespace {

constexpr std::size_t kMaxRestrictions = 256;  // bounded against floods of invented senders
constexpr std::size_t kMaxReasonChars = 200;

std::string snake(AuthVerdict v) {
  switch (v) {
    case AuthVerdict::kAccepted: return "accepted";
    case AuthVerdict::kUnsigned: return "unsigned";
    case AuthVerdict::kBadTag: return "bad_tag";
    case AuthVerdict::kStale: return "stale";
    case AuthVerdict::kFromFuture: return "from_future";
    case AuthVerdict::kReplayed: return "replayed";
  }
  return "bad_tag";
}

std::string clip(const std::string& s) {
  return s.size() <= kMaxReasonChars ? s : s.substr(0, kMaxReasonChars) + "...";
}

}  // namespace

const char* to_string(CommandOp op) {
  switch (op) {
    case CommandOp::kResume: return "RESUME";
    case CommandOp::kSlow: return "SLOW";
    case CommandOp::kStop: return "STOP";
  }
  return "STOP";
}

const char* to_string(RobotCommand::Source s) {
  switch (s) {
    case RobotCommand::Source::kStartup: return "startup";
    case RobotCommand::Source::kWatchdog: return "watchdog";
    case RobotCommand::Source::kMonitor: return "monitor";
    case RobotCommand::Source::kRestriction: return "restriction";
  }
  return "startup";
}

CommandGate::CommandGate(GateParams params, CommandAuthenticator auth)
    : params_(std::move(params)),
      auth_(std::move(auth)),
      startup_reason_("start-up: waiting for the first valid command from " + params_.monitor_sender) {}

CommandGate::Limit CommandGate::limit_of(const CommandFields& c, const std::string& prefix) {
  switch (c.op) {
    case CommandOp::kResume: return {kUnlimited, prefix + clip(c.reason)};
    case CommandOp::kSlow:
      if (std::isfinite(c.speed_limit_m_s) && c.speed_limit_m_s > 0.0) return {c.speed_limit_m_s, prefix + clip(c.reason)};
      return {0.0, prefix + "SLOW with invalid limit, treated as STOP: " + clip(c.reason)};
    case CommandOp::kStop: break;
  }
  return {0.0, prefix + clip(c.reason)};
}

bool CommandGate::monitor_fresh(TimeUs now_us) const {
  return monitor_ && now_us - monitor_arrival_us_ <= params_.command_timeout_us;
}

GateResult CommandGate::on_command(const CommandFields& c, const std::optional<AuthTag>& tag, TimeUs now_us) {
  std::erase_if(restrictions_, [&](const auto& kv) { return kv.second.expires_us <= now_us; });

  std::string auth_reason;
  if (!tag) {
    auth_reason = "unsigned";
  } else if (c.sender != params_.monitor_sender) {
    auth_reason = "not_monitor";
  } else {
    const AuthVerdict v = auth_.check(c, tag, now_us);
    if (v == AuthVerdict::kAccepted) {
      monitor_ = limit_of(c, "monitor: ");
      monitor_arrival_us_ = now_us;
      last_accepted_us_ = now_us;
      return {GateVerdict::kAccepted, "accepted"};
    }
    auth_reason = snake(v);
  }

  // Not an authenticated monitor command: at most a restriction.
  if (c.op == CommandOp::kResume) return {GateVerdict::kRejected, auth_reason};
  Limit l = limit_of(c, clip(c.sender) + " (" + auth_reason + "): ");
  const RobotCommand now_cmd = command(now_us);
  const double in_force = now_cmd.op == CommandOp::kStop ? 0.0
                          : now_cmd.op == CommandOp::kSlow ? now_cmd.limit_m_s
                                                           : kUnlimited;
  if (!(l.limit_m_s == 0.0 || l.limit_m_s < in_force)) return {GateVerdict::kRejected, auth_reason};
  if (restrictions_.size() >= kMaxRestrictions && !restrictions_.contains(c.sender)) {
    auto soonest = restrictions_.begin();
    for (auto it = restrictions_.begin(); it != restrictions_.end(); ++it)
      if (it->second.expires_us < soonest->second.expires_us) soonest = it;
    restrictions_.erase(soonest);
  }
  restrictions_[c.sender] = {std::move(l), now_us + params_.restriction_hold_us};
  return {GateVerdict::kRestriction, auth_reason};
}

RobotCommand CommandGate::command(TimeUs now_us) const {
  RobotCommand out;
  double limit = 0.0;
  if (!monitor_) {
    out.source = RobotCommand::Source::kStartup;
    out.reason = startup_reason_;
  } else if (!monitor_fresh(now_us)) {
    out.source = RobotCommand::Source::kWatchdog;
    out.reason = "watchdog: no valid command from " + params_.monitor_sender + " for " +
                 std::to_string((now_us - monitor_arrival_us_) / 1000) + " ms (timeout " +
                 std::to_string(params_.command_timeout_us / 1000) + " ms)";
  } else {
    out.source = RobotCommand::Source::kMonitor;
    limit = monitor_->limit_m_s;
    out.reason = monitor_->reason;
  }
  for (const auto& [sender, r] : restrictions_) {
    if (r.expires_us <= now_us || !(r.limit.limit_m_s < limit)) continue;
    limit = r.limit.limit_m_s;
    out.source = RobotCommand::Source::kRestriction;
    out.reason = r.limit.reason;
  }
  if (limit == 0.0) {
    out.op = CommandOp::kStop;
  } else if (std::isinf(limit)) {
    out.op = CommandOp::kResume;
  } else {
    out.op = CommandOp::kSlow;
    out.limit_m_s = limit;
  }
  return out;
}

void CommandGate::require_fresh_command(std::string why) {
  monitor_.reset();
  startup_reason_ = std::move(why);
}

std::optional<TimeUs> CommandGate::next_change_us(TimeUs now_us) const {
  std::optional<TimeUs> next;
  auto consider = [&](TimeUs t) {
    if (t > now_us && (!next || t < *next)) next = t;
  };
  if (monitor_fresh(now_us)) consider(monitor_arrival_us_ + params_.command_timeout_us + 1);
  for (const auto& [sender, r] : restrictions_) consider(r.expires_us);
  return next;
}

}  // namespace ssm::core
