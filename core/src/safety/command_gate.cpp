#include "ssm/core/safety/command_gate.hpp"

#include <cmath>

namespace ssm::core::inline safety {

namespace {

constexpr std::size_t kMaxRestrictions = 256;  // bounded against floods of invented senders
constexpr std::size_t kMaxReasonChars = 200;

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

CommandGate::CommandGate(GateParams params)
    : params_(std::move(params)),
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

bool CommandGate::monitor_fresh(TimeUs now_mono) const {
  return monitor_ && now_mono - monitor_arrival_mono_ <= params_.command_timeout_us;
}

GateResult CommandGate::on_command(const CommandFields& c, const ChannelVerdict& auth, TimeUs now_mono) {
  std::erase_if(restrictions_, [&](const auto& kv) { return kv.second.expires_mono <= now_mono; });

  // The verifier accepts only the configured monitor's sender name.
  if (auth.accepted) {
    monitor_ = limit_of(c, "monitor: ");
    monitor_arrival_mono_ = now_mono;
    last_accepted_mono_ = now_mono;
    return {GateVerdict::kAccepted, "accepted"};
  }
  const std::string auth_reason = to_string(auth.rejection);

  // Not an authenticated monitor command: at most a restriction.
  if (c.op == CommandOp::kResume) return {GateVerdict::kRejected, auth_reason};
  Limit l = limit_of(c, clip(c.sender) + " (" + auth_reason + "): ");
  const RobotCommand now_cmd = command(now_mono);
  const double in_force = now_cmd.op == CommandOp::kStop ? 0.0
                          : now_cmd.op == CommandOp::kSlow ? now_cmd.limit_m_s
                                                           : kUnlimited;
  if (!(l.limit_m_s == 0.0 || l.limit_m_s < in_force)) return {GateVerdict::kRejected, auth_reason};
  if (restrictions_.size() >= kMaxRestrictions && !restrictions_.contains(c.sender)) {
    auto soonest = restrictions_.begin();
    for (auto it = restrictions_.begin(); it != restrictions_.end(); ++it)
      if (it->second.expires_mono < soonest->second.expires_mono) soonest = it;
    restrictions_.erase(soonest);
  }
  restrictions_[c.sender] = {std::move(l), now_mono + params_.restriction_hold_us};
  return {GateVerdict::kRestriction, auth_reason};
}

RobotCommand CommandGate::command(TimeUs now_mono) const {
  RobotCommand out;
  double limit = 0.0;
  if (!monitor_) {
    out.source = RobotCommand::Source::kStartup;
    out.reason = startup_reason_;
  } else if (!monitor_fresh(now_mono)) {
    out.source = RobotCommand::Source::kWatchdog;
    out.reason = "watchdog: no valid command from " + params_.monitor_sender + " for " +
                 std::to_string((now_mono - monitor_arrival_mono_) / 1000) + " ms (timeout " +
                 std::to_string(params_.command_timeout_us / 1000) + " ms)";
  } else {
    out.source = RobotCommand::Source::kMonitor;
    limit = monitor_->limit_m_s;
    out.reason = monitor_->reason;
  }
  for (const auto& [sender, r] : restrictions_) {
    if (r.expires_mono <= now_mono || !(r.limit.limit_m_s < limit)) continue;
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

std::optional<TimeUs> CommandGate::next_change_us(TimeUs now_mono) const {
  std::optional<TimeUs> next;
  auto consider = [&](TimeUs t) {
    if (t > now_mono && (!next || t < *next)) next = t;
  };
  if (monitor_fresh(now_mono)) consider(monitor_arrival_mono_ + params_.command_timeout_us + 1);
  for (const auto& [sender, r] : restrictions_) consider(r.expires_mono);
  return next;
}

}  // namespace ssm::core::safety
