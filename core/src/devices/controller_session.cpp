#include "ssm/core/devices/controller_session.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "ssm/core/safety/speed_cap.hpp"

namespace ssm::core::inline devices {

namespace rl = robot_line;

namespace {

rl::BridgeOp bridge_op(CommandOp op) {
  switch (op) {
    case CommandOp::kResume: return rl::BridgeOp::kResume;
    case CommandOp::kSlow: return rl::BridgeOp::kSlow;
    case CommandOp::kStop: break;
  }
  return rl::BridgeOp::kStop;
}

// Shortest text that reads back to v (log lines).
std::string num(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string ms(DurationUs us) { return std::to_string(us / 1000); }

}  // namespace

const char* to_string(ControllerSession::Link l) {
  switch (l) {
    case ControllerSession::Link::kWaiting: return "waiting";
    case ControllerSession::Link::kConnecting: return "connecting";
    case ControllerSession::Link::kAwaitingHello: return "awaiting_hello";
    case ControllerSession::Link::kReady: return "ready";
  }
  return "waiting";
}

std::string describe(const RobotCommand& c) {
  std::string s = to_string(c.op);
  if (c.op == CommandOp::kSlow) s += " " + std::to_string(c.limit_m_s) + " m/s";
  return s + " (" + c.reason + ")";
}

ControllerSession::ControllerSession(ControllerSessionConfig config)
    : cfg_(std::move(config)),
      backoff_(cfg_.reconnect_min_us, cfg_.reconnect_max_us),
      acks_(cfg_.ack_timeout_us) {}

std::optional<DurationUs> ControllerSession::controller_offset_us() const {
  if (!controller_clock_.initialized()) return std::nullopt;
  return controller_clock_.offset_us();
}

void ControllerSession::log(LogLevel level, std::string key, std::string text) {
  out_.emplace_back(Log{level, std::move(key), std::move(text)});
}

// ---------------------------------------------------------------- timers

ControllerSession::Actions ControllerSession::tick(TimeUs now, const RobotCommand& command) {
  if (link_ == Link::kWaiting && now >= next_connect_mono_) {
    link_ = Link::kConnecting;  // link_status_ keeps why the last attempt ended
    connect_started_mono_ = now;
    out_.emplace_back(Connect{});
  }
  if (link_ == Link::kConnecting && now - connect_started_mono_ > cfg_.controller_timeout_us)
    disconnect(cfg_.controller + ": connect timed out after " + ms(cfg_.controller_timeout_us) + " ms", now);
  if (!connected()) {
    update_command(now, command, false);
    return take();
  }
  if (now - last_rx_mono_ > cfg_.controller_timeout_us) {
    disconnect("controller silent for " + ms(now - last_rx_mono_) + " ms", now);
    update_command(now, command, false);
    return take();
  }
  bool resend = false;
  for (const auto& o : acks_.expire(now)) {
    count("acks_missing");
    log(LogLevel::kWarn, "ack_missing",
        "no ACK within " + ms(cfg_.ack_timeout_us) + " ms for " + rl::to_keyword(o.op) + " " + std::to_string(o.seq));
    if (o.seq == command_seq_) resend = true;  // the command in force may not have arrived
  }
  if (resend) count("command_resends");
  // A gap of 3 heartbeat periods (the caller stalled) may have tripped the
  // controller's watchdog (0.2 s = 4 periods by default), after which it waits
  // for a new SLOW or RESUME: send the command in force again.
  if (now - last_sent_mono_ > 3 * cfg_.heartbeat_period_us) {
    count("stall_resends");
    log(LogLevel::kWarn, "stall",
        "no line sent to the controller for " + ms(now - last_sent_mono_) + " ms: re-sending the command in force");
    resend = true;
  }
  update_command(now, command, resend);
  if (now >= next_heartbeat_mono_) {
    send_line(rl::BridgeOp::kHeartbeat, 0.0, now);
    // Fixed rate; after a stall start afresh rather than send a burst.
    next_heartbeat_mono_ += cfg_.heartbeat_period_us;
    if (next_heartbeat_mono_ <= now) next_heartbeat_mono_ = now + cfg_.heartbeat_period_us;
  }
  return take();
}

std::optional<TimeUs> ControllerSession::next_deadline_us() const {
  switch (link_) {
    case Link::kWaiting: return next_connect_mono_;
    case Link::kConnecting: return connect_started_mono_ + cfg_.controller_timeout_us + 1;
    case Link::kAwaitingHello:
    case Link::kReady: break;
  }
  TimeUs next = std::min(next_heartbeat_mono_, last_rx_mono_ + cfg_.controller_timeout_us + 1);
  if (const auto ack = acks_.next_deadline_us()) next = std::min(next, *ack);
  return next;
}

// ---------------------------------------------------------------- commands

void ControllerSession::update_command(TimeUs now, const RobotCommand& desired, bool force) {
  const bool trip =
      desired.source == RobotCommand::Source::kWatchdog && command_.source != RobotCommand::Source::kWatchdog;
  if (trip) {
    count("watchdog_trips");
    log(LogLevel::kWarn, "", "STOP: " + desired.reason);
  }
  if (!desired.same_motion(command_) || desired.source != command_.source)
    log(LogLevel::kInfo, "", "command in force: " + describe(desired));
  command_ = desired;
  if (!connected()) return;
  // No motion before the controller said HELLO.
  const RobotCommand to_send = link_ == Link::kReady
                                   ? desired
                                   : RobotCommand{CommandOp::kStop, 0.0, RobotCommand::Source::kStartup,
                                                  "waiting for the controller's HELLO"};
  // A watchdog trip re-sends STOP even when STOP is already in force.
  if (sent_ && to_send.same_motion(*sent_) && !trip && !force) return;
  send_command(to_send, now);
}

void ControllerSession::send_command(const RobotCommand& c, TimeUs now) {
  send_line(bridge_op(c.op), c.limit_m_s, now);
  command_seq_ = seq_;
  sent_ = c;
  acked_.reset();
  count("commands_sent");
}

void ControllerSession::send_line(rl::BridgeOp op, double limit_m_s, TimeUs now) {
  const rl::BridgeLine line{op, ++seq_, limit_m_s};
  out_.emplace_back(SendLine{line, rl::format(line)});
  acks_.sent(line.seq, op, now);
  last_sent_mono_ = now;
  count("lines_sent");
}

// ---------------------------------------------------------------- connection

ControllerSession::Actions ControllerSession::on_connected(TimeUs now) {
  if (link_ != Link::kConnecting) return {};
  count("connects");
  log(LogLevel::kInfo, "", "connected to the controller at " + cfg_.controller);
  link_ = Link::kAwaitingHello;
  link_status_ = "connected, awaiting HELLO";
  last_rx_mono_ = now;
  seq_ = 0;
  command_seq_ = -1;
  last_ack_seq_ = -1;
  last_state_seq_.reset();
  sent_.reset();
  acked_.reset();
  splitter_.reset();
  acks_.reset();
  controller_clock_ = ClockOffsetEstimator();
  clock_resets_seen_ = 0;
  next_heartbeat_mono_ = now + cfg_.heartbeat_period_us;
  // Whatever was in force before, the robot stays stopped on a new connection
  // until the monitor's next valid command; the first line is a STOP.
  out_.emplace_back(RequireFreshCommand{"connected to the controller: STOP until the next valid command from " +
                                        cfg_.monitor_sender});
  send_command(RobotCommand{CommandOp::kStop, 0.0, RobotCommand::Source::kStartup, "waiting for the controller's HELLO"},
               now);
  return take();
}

ControllerSession::Actions ControllerSession::on_disconnected(const std::string& reason, TimeUs now) {
  if (link_ != Link::kWaiting) disconnect(reason, now);
  return take();
}

void ControllerSession::disconnect(const std::string& why, TimeUs now) {
  const DurationUs delay_us = backoff_.current_us();
  if (connected()) {
    count("disconnects");
    log(LogLevel::kWarn, "", "controller connection lost: " + why + "; reconnecting in " + ms(delay_us) + " ms");
  } else {
    count("connect_failures");
    // `why` names the address (common/tcp.hpp's convention).
    log(LogLevel::kWarn, "connect", "cannot connect to the controller: " + why + "; retrying in " + ms(delay_us) + " ms");
  }
  out_.emplace_back(Disconnect{why});
  link_ = Link::kWaiting;
  link_status_ = why;
  sent_.reset();
  acked_.reset();
  next_connect_mono_ = backoff_.failed(now);
}

// ---------------------------------------------------------------- controller lines

ControllerSession::Actions ControllerSession::on_bytes(std::string_view bytes, TimeUs now) {
  if (!connected()) return {};
  const std::uint64_t oversize_before = splitter_.oversize_lines();
  for (const std::string& line : splitter_.feed(bytes)) {
    handle_line(line, now);
    if (!connected()) return take();  // the line closed the connection
  }
  if (const auto n = splitter_.oversize_lines() - oversize_before; n > 0) {
    count("parse_errors", n);
    count("oversize_lines", n);
    log(LogLevel::kWarn, "oversize", "controller line longer than " + std::to_string(rl::kMaxLineBytes) +
                                         " bytes dropped");
  }
  return take();
}

ControllerSession::Actions ControllerSession::on_line(std::string_view line, TimeUs now) {
  if (connected()) handle_line(line, now);
  return take();
}

void ControllerSession::handle_line(std::string_view line, TimeUs now) {
  const auto parsed = rl::parse_controller_line(line);
  if (!parsed) {
    count("parse_errors");
    log(LogLevel::kWarn, "parse",
        "bad controller line (" + parsed.error + "): '" + std::string(line.substr(0, 120)) + "'");
    return;
  }
  last_rx_mono_ = now;  // only valid lines prove the controller alive
  std::visit([&](const auto& v) {
    using T = std::decay_t<decltype(v)>;
    if constexpr (std::is_same_v<T, rl::Hello>) on_hello(v, now);
    else if constexpr (std::is_same_v<T, rl::State>) on_state(v, now);
    else on_ack(v, now);
  }, *parsed.value);
}

void ControllerSession::on_hello(const rl::Hello& h, TimeUs now) {
  if (link_ == Link::kReady) {
    count("protocol_errors");
    log(LogLevel::kWarn, "hello", "second HELLO on one connection ignored");
    return;
  }
  if (h.version != rl::kProtocolVersion) {
    count("protocol_errors");
    log(LogLevel::kError, "",
        "controller speaks protocol version " + std::to_string(h.version) + ", this bridge version " +
            std::to_string(rl::kProtocolVersion));
    return disconnect("unsupported protocol version " + std::to_string(h.version), now);
  }
  if (h.njoints != cfg_.njoints) {
    count("protocol_errors");
    controller_error_ = "controller robot '" + h.robot_name + "' has " + std::to_string(h.njoints) +
                        " joints, the model '" + cfg_.robot_name + "' " + std::to_string(cfg_.njoints);
    log(LogLevel::kError, "", controller_error_ + ": closing");
    return disconnect(controller_error_, now);
  }
  if (h.robot_name != cfg_.robot_name)
    log(LogLevel::kWarn, "",
        "controller robot is '" + h.robot_name + "', the model '" + cfg_.robot_name +
            "' (same joint count: carrying on)");
  log(LogLevel::kInfo, "", "controller HELLO: robot '" + h.robot_name + "', " + std::to_string(h.njoints) + " joints");
  controller_error_.clear();
  link_ = Link::kReady;
  link_status_ = "ready";
  backoff_.succeeded();
  // The command in force goes out at the next tick(), which has it fresh.
}

void ControllerSession::on_state(const rl::State& s, TimeUs now) {
  if (link_ != Link::kReady) {
    count("protocol_errors");
    log(LogLevel::kWarn, "state before hello", "STATE before HELLO dropped");
    return;
  }
  if (static_cast<int>(s.joints.size()) != cfg_.njoints) {
    count("protocol_errors");
    log(LogLevel::kWarn, "njoints",
        "STATE " + std::to_string(s.seq) + " has " + std::to_string(s.joints.size()) + " joints, the model " +
            std::to_string(cfg_.njoints) + ": dropped");
    return;
  }
  if (last_state_seq_ && s.seq != *last_state_seq_ + 1) count("state_seq_gaps");
  last_state_seq_ = s.seq;

  // The controller's clock mapped onto the monotonic clock: a wall-clock step
  // never disturbs the estimate (the caller adds wall minus monotonic).
  const TimeUs controller_us = static_cast<TimeUs>(std::llround(s.time_s * 1e6));
  const TimeUs sampled_mono = controller_clock_.update(controller_us, now);
  if (controller_clock_.resets() != clock_resets_seen_) {
    count("controller_clock_resets", static_cast<std::uint64_t>(controller_clock_.resets() - clock_resets_seen_));
    clock_resets_seen_ = controller_clock_.resets();
  }
  out_.emplace_back(PublishState{s, sampled_mono, controller_us, last_ack_seq_});
  count("states");
  last_state_mono_ = now;

  // Trust, but verify: under an acknowledged SLOW the override must respect the cap.
  if (acked_ && acked_->op == CommandOp::kSlow && s.motion != rl::Motion::kPaused &&
      s.override > slow_override(acked_->limit_m_s, s.speed_m_s) + 1e-6) {
    count("override_violations");
    log(LogLevel::kError, "override",
        "controller override " + num(s.override) + " exceeds the cap min(1, " + num(acked_->limit_m_s) + " / " +
            num(s.speed_m_s) + ")");
  }
}

void ControllerSession::on_ack(const rl::Ack& a, TimeUs now) {
  const AckTracker::Outcome o = acks_.acked(a.seq, now);
  switch (o.result) {
    case AckTracker::Result::kOnTime: count("acks_ok"); break;
    case AckTracker::Result::kLate: count("acks_late"); break;
    case AckTracker::Result::kUnknown:
      count("acks_unknown");
      count("protocol_errors");
      log(LogLevel::kWarn, "ack unknown",
          "ACK for seq " + std::to_string(a.seq) + " that was not sent or already acknowledged");
      return;
  }
  last_ack_latency_us_ = o.latency_us;
  last_ack_seq_ = std::max(last_ack_seq_, a.seq);
  if (!a.ok) {
    count("acks_err");
    if (o.op == rl::BridgeOp::kStop) {
      controller_error_ = "controller refused STOP " + std::to_string(a.seq) + ": " + a.text;
      log(LogLevel::kError, "", controller_error_);
    } else {
      log(LogLevel::kWarn, "ack err",
          std::string("controller refused ") + rl::to_keyword(o.op) + " " + std::to_string(a.seq) + ": " + a.text);
    }
    return;
  }
  if (a.seq == command_seq_) {
    acked_ = sent_;
    if (o.op == rl::BridgeOp::kStop) controller_error_.clear();
  }
}

// ---------------------------------------------------------------- HEALTH

HealthVerdict controller_health(const ControllerSession& session, const RobotCommand& command,
                                const std::optional<std::string>& clock_skew) {
  if (session.link() != ControllerSession::Link::kReady)
    return {HealthLevel::kError, std::string("controller ") + to_string(session.link()) + ": " + session.link_status()};
  if (!session.controller_error().empty()) return {HealthLevel::kError, session.controller_error()};
  // The monitor's commands may be judged against a wrong window: say so.
  if (clock_skew) return {HealthLevel::kWarn, *clock_skew + "; " + describe(command)};
  if (command.op == CommandOp::kStop &&
      (command.source == RobotCommand::Source::kWatchdog || command.source == RobotCommand::Source::kStartup))
    return {HealthLevel::kWarn, describe(command)};
  return {HealthLevel::kOk, describe(command)};
}

}  // namespace ssm::core::devices
