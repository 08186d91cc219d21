#include "robot_bridge/bridge_app.hpp"

#include <poll.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

#include "robot_bridge/lcm_convert.hpp"
#include "ssm/common/command_codec.hpp"
#include "ssm/core/safety/speed_cap.hpp"

namespace ssm::robot_bridge {

namespace rl = core::robot_line;
using core::CommandOp;
using core::RobotCommand;

namespace {

rl::BridgeOp bridge_op(CommandOp op) {
  switch (op) {
    case CommandOp::kResume: return rl::BridgeOp::kResume;
    case CommandOp::kSlow: return rl::BridgeOp::kSlow;
    case CommandOp::kStop: break;
  }
  return rl::BridgeOp::kStop;
}

std::string describe(const RobotCommand& c) {
  std::string s = core::to_string(c.op);
  if (c.op == CommandOp::kSlow) s += " " + std::to_string(c.limit_m_s) + " m/s";
  return s + " (" + c.reason + ")";
}

}  // namespace

const char* to_string(BridgeApp::Link l) {
  switch (l) {
    case BridgeApp::Link::kWaiting: return "waiting";
    case BridgeApp::Link::kConnecting: return "connecting";
    case BridgeApp::Link::kAwaitingHello: return "awaiting_hello";
    case BridgeApp::Link::kReady: return "ready";
  }
  return "waiting";
}

BridgeApp::BridgeApp(lcm::LCM& lcm, const common::Clock& clock, BridgeConfig config)
    : lcm_(lcm),
      clock_(clock),
      cfg_(std::move(config)),
      health_(lcm, "robot_bridge", cfg_.instance, cfg_.health_rate_hz, cfg_.channels.health),
      // Metrics "rejected_<reason>": every SSM_COMMAND that is not the monitor's, authenticated.
      command_in_(cfg_.channels.command, cfg_.command_input, &health_, ""),
      // A restarted bridge continues above its old sequence numbers.
      signer_(cfg_.signing.sender, cfg_.signing.key, clock.now_utime()),
      gate_(core::GateParams{cfg_.monitor_sender(), cfg_.command_timeout_us, cfg_.restriction_hold_us}),
      circles_(cfg_.model, cfg_.velocity),
      acks_(cfg_.ack_timeout_us),
      backoff_us_(cfg_.reconnect_min_us) {
  lcm_.subscribe(cfg_.channels.command, &BridgeApp::on_command_message, this);
  command_ = gate_.command(clock_.now_mono());
  spdlog::info("robot_bridge: controller {}:{}, robot {} ({} joints), monitor '{}' ({} key(s)), command timeout {} ms, "
               "signing as '{}'",
               cfg_.controller_host, cfg_.controller_port, cfg_.model.name, cfg_.model.dof(), cfg_.monitor_sender(),
               cfg_.command_input.keys.size(), cfg_.command_timeout_us / 1000, cfg_.signing.sender);
}

// ---------------------------------------------------------------- main loop

void BridgeApp::spin_once(int max_wait_ms) {
  const TimeUs now = clock_.now_mono();
  pollfd fds[2] = {};
  nfds_t n = 0;
  fds[n++] = {lcm_.getFileno(), POLLIN, 0};
  if (tcp_.fd() >= 0) {
    short events = POLLIN;
    if (tcp_.state() == TcpLink::State::kConnecting || tcp_.wants_write()) events |= POLLOUT;
    fds[n++] = {tcp_.fd(), events, 0};
  }
  const int rc = ::poll(fds, n, wait_ms(now, max_wait_ms));
  if (rc > 0) {
    if (fds[0].revents & POLLIN) {
      // Drain what is queued, bounded so the controller is served too.
      for (int i = 0; i < 64 && lcm_.handleTimeout(0) > 0; ++i) {}
    }
    if (n > 1 && fds[1].revents) handle_link_io(fds[1].revents, clock_.now_mono());
  }
  tick();
}

int BridgeApp::wait_ms(TimeUs now, int max_wait_ms) const {
  TimeUs next = now + static_cast<TimeUs>(max_wait_ms) * 1000;
  auto consider = [&](std::optional<TimeUs> t) {
    if (t) next = std::min(next, *t);
  };
  consider(gate_.next_change_us(now));
  if (link_ == Link::kWaiting) consider(next_connect_mono_);
  if (link_ == Link::kAwaitingHello || link_ == Link::kReady) {
    consider(next_heartbeat_mono_);
    consider(acks_.next_deadline_us());
    consider(last_rx_mono_ + cfg_.controller_timeout_us + 1);
  }
  if (next <= now) return 0;
  return static_cast<int>((next - now + 999) / 1000);  // round up: do not wake early and spin
}

void BridgeApp::tick() {
  const TimeUs now = clock_.now_mono();
  if (link_ == Link::kWaiting && now >= next_connect_mono_) try_connect(now);
  if (link_ == Link::kConnecting && now - connect_started_mono_ > cfg_.controller_timeout_us)
    disconnect("connect timed out", now);
  if (link_ == Link::kAwaitingHello || link_ == Link::kReady) {
    if (now - last_rx_mono_ > cfg_.controller_timeout_us) {
      disconnect("controller silent for " + std::to_string((now - last_rx_mono_) / 1000) + " ms", now);
    } else {
      bool resend = false;
      for (const auto& o : acks_.expire(now)) {
        health_.count("acks_missing");
        if (log_allowed("ack_missing", now))
          spdlog::warn("no ACK within {} ms for {} {}", cfg_.ack_timeout_us / 1000, rl::to_keyword(o.op), o.seq);
        if (o.seq == command_seq_) resend = true;  // the command in force may not have arrived
      }
      if (resend) health_.count("command_resends");
      // A gap of 3 heartbeat periods (this loop stalled) may have tripped the
      // controller's watchdog (0.2 s = 4 periods by default), after which it
      // waits for a new SLOW or RESUME: send the command in force again.
      if (now - last_sent_mono_ > 3 * cfg_.heartbeat_period_us) {
        health_.count("stall_resends");
        if (log_allowed("stall", now))
          spdlog::warn("no line sent to the controller for {} ms: re-sending the command in force",
                       (now - last_sent_mono_) / 1000);
        resend = true;
      }
      update_command(now, resend);
      if (link_ != Link::kWaiting && now >= next_heartbeat_mono_) {
        send_line(rl::BridgeOp::kHeartbeat, 0.0, now);
        // Fixed rate; after a stall start afresh rather than send a burst.
        next_heartbeat_mono_ += cfg_.heartbeat_period_us;
        if (next_heartbeat_mono_ <= now) next_heartbeat_mono_ = now + cfg_.heartbeat_period_us;
      }
    }
  } else {
    update_command(now);
  }
  update_health(now);
}

// ---------------------------------------------------------------- SSM_COMMAND

void BridgeApp::on_command_message(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
  const TimeUs now = clock_.now_mono();
  ssm::ssm_command_t msg;
  if (msg.decode(rbuf->data, 0, static_cast<int>(rbuf->data_size)) < 0) {
    health_.count("decode_errors");
    if (log_allowed("decode", now)) spdlog::warn("{}: cannot decode ssm_command_t ({} bytes)", channel, rbuf->data_size);
    return;
  }
  health_.count("commands_received");
  const common::DecodedCommand in = common::decode_command(msg);
  if (!in.op_known) {
    health_.count("commands_unknown_op");
    if (log_allowed("op", now))
      spdlog::warn("{}: command from '{}' has unknown op {}: treated as STOP", channel, in.fields.sender, msg.op);
  }
  // Tag over the received bytes, sender, age window, sequence. A rejection is
  // counted ("rejected_<reason>") and logged as "rogue" by the SignedInput;
  // the gate may still obey it as a restriction (anyone may stop the robot).
  const bool accepted = command_in_.accept(rbuf, msg, clock_);
  const core::ChannelVerdict verdict =
      accepted ? core::ChannelVerdict{true, core::Rejection::kUnsigned, {}} : command_in_.verifier().last_rejection();
  const core::GateResult r = gate_.on_command(in.fields, verdict, now);
  switch (r.verdict) {
    case core::GateVerdict::kAccepted: health_.count("commands_accepted"); break;
    case core::GateVerdict::kRestriction:
      health_.count("commands_restriction");
      if (log_allowed("restriction " + in.fields.sender, now))
        spdlog::info("{} {} from '{}' ({}) obeyed as a restriction: {}", channel, core::to_string(in.fields.op),
                     in.fields.sender, r.reason, in.fields.reason);
      break;
    case core::GateVerdict::kRejected:
      health_.count("commands_ignored");
      if (log_allowed("rejected " + r.reason, now))
        spdlog::warn("{}: rogue {} from '{}' seq {} ignored ({}): only an authenticated command from '{}' may let "
                     "the robot move",
                     channel, core::to_string(in.fields.op), in.fields.sender, in.fields.seq, r.reason,
                     cfg_.monitor_sender());
      break;
  }
  // At once: a STOP must not wait for the next tick.
  update_command(now);
}

void BridgeApp::update_command(TimeUs now, bool force) {
  const RobotCommand desired = gate_.command(now);
  const bool trip = desired.source == RobotCommand::Source::kWatchdog && last_source_ != RobotCommand::Source::kWatchdog;
  if (trip) {
    health_.count("watchdog_trips");
    spdlog::warn("STOP: {}", desired.reason);
  }
  if (!desired.same_motion(command_) || desired.source != command_.source)
    spdlog::info("command in force: {}", describe(desired));
  last_source_ = desired.source;
  command_ = desired;
  if (link_ != Link::kAwaitingHello && link_ != Link::kReady) return;

  RobotCommand to_send = desired;
  if (link_ != Link::kReady) {  // no motion before the controller said HELLO
    to_send = RobotCommand{CommandOp::kStop, 0.0, RobotCommand::Source::kStartup, "waiting for the controller's HELLO"};
  }
  // A watchdog trip re-sends STOP even when STOP is already in force.
  if (sent_ && to_send.same_motion(*sent_) && !trip && !force) return;
  if (send_line(bridge_op(to_send.op), to_send.limit_m_s, now)) {
    command_seq_ = seq_;
    sent_ = to_send;
    acked_.reset();
    health_.count("commands_sent");
  }
}

// ---------------------------------------------------------------- controller link

void BridgeApp::try_connect(TimeUs now) {
  std::string error;
  connect_started_mono_ = now;
  if (!tcp_.start_connect(cfg_.controller_host, cfg_.controller_port, error)) {
    disconnect(error, now);
    return;
  }
  link_ = Link::kConnecting;
  if (tcp_.state() == TcpLink::State::kConnected) on_connected(now);
}

void BridgeApp::on_connected(TimeUs now) {
  health_.count("connects");
  spdlog::info("connected to the controller at {}:{}", cfg_.controller_host, cfg_.controller_port);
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
  circles_.reset();
  controller_clock_ = core::ClockOffsetEstimator();
  clock_resets_seen_ = 0;
  next_heartbeat_mono_ = now + cfg_.heartbeat_period_us;
  // Whatever was in force before, the robot stays stopped on a new connection
  // until the monitor's next valid command.
  gate_.require_fresh_command("connected to the controller: STOP until the next valid command from " +
                              cfg_.monitor_sender());
  update_command(now);
}

void BridgeApp::disconnect(const std::string& why, TimeUs now) {
  if (link_ == Link::kAwaitingHello || link_ == Link::kReady) {
    health_.count("disconnects");
    spdlog::warn("controller connection lost: {}; reconnecting in {} ms", why, backoff_us_ / 1000);
  } else {
    health_.count("connect_failures");
    if (log_allowed("connect", now))
      spdlog::warn("cannot connect to the controller at {}:{}: {}; retrying in {} ms", cfg_.controller_host,
                   cfg_.controller_port, why, backoff_us_ / 1000);
  }
  tcp_.close();
  link_ = Link::kWaiting;
  link_status_ = why;
  sent_.reset();
  acked_.reset();
  next_connect_mono_ = now + backoff_us_;
  backoff_us_ = std::min(2 * backoff_us_, cfg_.reconnect_max_us);
}

void BridgeApp::handle_link_io(short revents, TimeUs now) {
  std::string error;
  if (link_ == Link::kConnecting) {
    if (!(revents & (POLLOUT | POLLERR | POLLHUP))) return;
    if (!tcp_.finish_connect(error)) return disconnect(error, now);
    on_connected(now);
    return;
  }
  if ((revents & POLLOUT) && !tcp_.flush(error)) return disconnect(error, now);
  if (!(revents & (POLLIN | POLLERR | POLLHUP))) return;
  std::string bytes;
  const TcpLink::Read r = tcp_.read_some(bytes, error);
  if (!bytes.empty()) {
    const std::uint64_t oversize_before = splitter_.oversize_lines();
    for (const std::string& line : splitter_.feed(bytes)) {
      on_line(line, now);
      if (link_ == Link::kWaiting) return;  // the line closed the connection
    }
    if (const auto n = splitter_.oversize_lines() - oversize_before; n > 0) {
      health_.count("parse_errors", static_cast<double>(n));
      health_.count("oversize_lines", static_cast<double>(n));
      if (log_allowed("oversize", now)) spdlog::warn("controller line longer than {} bytes dropped", rl::kMaxLineBytes);
    }
  }
  if (r == TcpLink::Read::kClosed) disconnect(error, now);
}

void BridgeApp::on_line(const std::string& line, TimeUs now) {
  const auto parsed = rl::parse_controller_line(line);
  if (!parsed) {
    health_.count("parse_errors");
    if (log_allowed("parse", now)) spdlog::warn("bad controller line ({}): '{}'", parsed.error, line.substr(0, 120));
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

void BridgeApp::on_hello(const rl::Hello& h, TimeUs now) {
  if (link_ == Link::kReady) {
    health_.count("protocol_errors");
    if (log_allowed("hello", now)) spdlog::warn("second HELLO on one connection ignored");
    return;
  }
  if (h.version != rl::kProtocolVersion) {
    health_.count("protocol_errors");
    spdlog::error("controller speaks protocol version {}, this bridge version {}", h.version, rl::kProtocolVersion);
    return disconnect("unsupported protocol version " + std::to_string(h.version), now);
  }
  if (h.njoints != cfg_.model.dof()) {
    health_.count("protocol_errors");
    controller_error_ = "controller robot '" + h.robot_name + "' has " + std::to_string(h.njoints) +
                        " joints, the model '" + cfg_.model.name + "' " + std::to_string(cfg_.model.dof());
    spdlog::error("{}: closing", controller_error_);
    return disconnect(controller_error_, now);
  }
  if (h.robot_name != cfg_.model.name)
    spdlog::warn("controller robot is '{}', the model '{}' (same joint count: carrying on)", h.robot_name, cfg_.model.name);
  spdlog::info("controller HELLO: robot '{}', {} joints", h.robot_name, h.njoints);
  controller_error_.clear();
  link_ = Link::kReady;
  link_status_ = "ready";
  backoff_us_ = cfg_.reconnect_min_us;
  update_command(now);
}

void BridgeApp::on_state(const rl::State& s, TimeUs now) {
  if (link_ != Link::kReady) {
    health_.count("protocol_errors");
    if (log_allowed("state before hello", now)) spdlog::warn("STATE before HELLO dropped");
    return;
  }
  if (static_cast<int>(s.joints.size()) != cfg_.model.dof()) {
    health_.count("protocol_errors");
    if (log_allowed("njoints", now))
      spdlog::warn("STATE {} has {} joints, the model {}: dropped", s.seq, s.joints.size(), cfg_.model.dof());
    return;
  }
  if (last_state_seq_ && s.seq != *last_state_seq_ + 1) health_.count("state_seq_gaps");
  last_state_seq_ = s.seq;

  const TimeUs controller_us = static_cast<TimeUs>(std::llround(s.time_s * 1e6));
  // The controller's clock mapped onto our monotonic clock (a wall-clock step
  // never disturbs the estimate), then onto the epoch clock as it reads now:
  // the stamps are epoch time (docs/time.md).
  epoch_minus_mono_us_ = clock_.now_utime() - now;
  const TimeUs utime = controller_clock_.update(controller_us, now) + epoch_minus_mono_us_;
  if (controller_clock_.resets() != clock_resets_seen_) {
    health_.count("controller_clock_resets", controller_clock_.resets() - clock_resets_seen_);
    clock_resets_seen_ = controller_clock_.resets();
  }
  const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(s.joints.data(), static_cast<Eigen::Index>(s.joints.size()));
  const auto circles = circles_.update(s.time_s, q);
  ssm::robot_state_t state_msg = to_lcm(s, utime, controller_us, last_ack_seq_);
  ssm::robot_circles_t circles_msg = to_lcm(circles, s, utime);
  const TimeUs sent_utime = clock_.now_utime();
  signer_.publish(lcm_, cfg_.channels.state, state_msg, sent_utime);
  signer_.publish(lcm_, cfg_.channels.circles, circles_msg, sent_utime);
  health_.count("states");
  last_state_mono_ = now;

  // Trust, but verify: under an acknowledged SLOW the override must respect the cap.
  if (acked_ && acked_->op == CommandOp::kSlow && s.motion != rl::Motion::kPaused &&
      s.override > core::slow_override(acked_->limit_m_s, s.speed_m_s) + 1e-6) {
    health_.count("override_violations");
    if (log_allowed("override", now))
      spdlog::error("controller override {} exceeds the cap min(1, {} / {})", s.override, acked_->limit_m_s, s.speed_m_s);
  }
}

void BridgeApp::on_ack(const rl::Ack& a, TimeUs now) {
  const core::AckTracker::Outcome o = acks_.acked(a.seq, now);
  switch (o.result) {
    case core::AckTracker::Result::kOnTime: health_.count("acks_ok"); break;
    case core::AckTracker::Result::kLate: health_.count("acks_late"); break;
    case core::AckTracker::Result::kUnknown:
      health_.count("acks_unknown");
      health_.count("protocol_errors");
      if (log_allowed("ack unknown", now)) spdlog::warn("ACK for seq {} that was not sent or already acknowledged", a.seq);
      return;
  }
  health_.set("ack_latency_s", core::us_to_s(o.latency_us));
  last_ack_seq_ = std::max(last_ack_seq_, a.seq);
  if (!a.ok) {
    health_.count("acks_err");
    if (o.op == rl::BridgeOp::kStop) {
      controller_error_ = "controller refused STOP " + std::to_string(a.seq) + ": " + a.text;
      spdlog::error("{}", controller_error_);
    } else if (log_allowed("ack err", now)) {
      spdlog::warn("controller refused {} {}: {}", rl::to_keyword(o.op), a.seq, a.text);
    }
    return;
  }
  if (a.seq == command_seq_) {
    acked_ = sent_;
    if (o.op == rl::BridgeOp::kStop) controller_error_.clear();
  }
}

bool BridgeApp::send_line(rl::BridgeOp op, double limit_m_s, TimeUs now) {
  const rl::BridgeLine line{op, ++seq_, limit_m_s};
  std::string error;
  if (!tcp_.write(rl::format(line), error)) {
    disconnect(error, now);
    return false;
  }
  acks_.sent(line.seq, op, now);
  last_sent_mono_ = now;
  health_.count("lines_sent");
  if (op != rl::BridgeOp::kHeartbeat) spdlog::debug("sent {}", rl::format(line).substr(0, 40));
  return true;
}

// ---------------------------------------------------------------- HEALTH

void BridgeApp::update_health(TimeUs now) {
  health_.set("connected", link_ == Link::kReady ? 1.0 : 0.0);
  health_.set("link_state", static_cast<double>(link_));
  health_.set("command_op", static_cast<double>(command_.op));
  health_.set("command_limit_m_s", command_.op == CommandOp::kSlow ? command_.limit_m_s : 0.0);
  health_.set("command_source", static_cast<double>(command_.source));
  health_.set("sent_op", sent_ ? static_cast<double>(sent_->op) : -1.0);
  if (const auto t = gate_.last_accepted_mono()) health_.set("monitor_command_age_s", core::us_to_s(now - *t));
  if (last_state_mono_) health_.set("state_age_s", core::us_to_s(now - *last_state_mono_));
  if (controller_clock_.initialized())
    health_.set("clock_offset_s", core::us_to_s(controller_clock_.offset_us() + epoch_minus_mono_us_));
  health_.set("acks_pending", static_cast<double>(acks_.pending()));
  command_in_.report(health_, now);  // "clock_ahead_ms", "accepted"
  const auto skew = command_in_.skew_fault(now);

  if (link_ != Link::kReady) {
    health_.set_level(ssm::health_t::LEVEL_ERROR, std::string("controller ") + to_string(link_) + ": " + link_status_);
  } else if (!controller_error_.empty()) {
    health_.set_level(ssm::health_t::LEVEL_ERROR, controller_error_);
  } else if (skew) {
    // The monitor's commands may be judged against a wrong window: say so.
    health_.set_level(ssm::health_t::LEVEL_WARN, *skew + "; " + describe(command_));
  } else if (command_.op == CommandOp::kStop && (command_.source == RobotCommand::Source::kWatchdog ||
                                                   command_.source == RobotCommand::Source::kStartup)) {
    health_.set_level(ssm::health_t::LEVEL_WARN, describe(command_));
  } else {
    health_.set_level(ssm::health_t::LEVEL_OK, describe(command_));
  }
  health_.maybe_publish(clock_);
}

bool BridgeApp::log_allowed(const std::string& key, TimeUs now) {
  if (last_log_mono_.size() > 256) last_log_mono_.clear();
  auto [it, inserted] = last_log_mono_.try_emplace(key, now);
  if (inserted) return true;
  if (now - it->second < 1'000'000) return false;
  it->second = now;
  return true;
}

}  // namespace ssm::robot_bridge
