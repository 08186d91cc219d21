#include "ssm/core/devices/ur_session.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <Eigen/Geometry>

namespace ssm::core::inline devices {

namespace db = ur_dashboard;

namespace {
std::string fmt(double v, int decimals = 3) {
  char b[48];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  return b;
}
std::string ms(DurationUs us) { return std::to_string(us / 1000) + " ms"; }
bool all_finite(const rtde::Vector6d& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}
}  // namespace

double slider_fraction_for(const RobotCommand& c, double programmed_speed_m_s, double min_fraction) {
  switch (c.op) {
    case CommandOp::kResume: return 1.0;
    case CommandOp::kSlow: {
      const double f = c.limit_m_s / programmed_speed_m_s;
      if (!std::isfinite(f)) return min_fraction;  // NaN limit or speed: STOP
      return std::clamp(f, min_fraction, 1.0);
    }
    case CommandOp::kStop: break;
  }
  return min_fraction;
}

const char* to_string(UrSession::Link l) {
  switch (l) {
    case UrSession::Link::kWaiting: return "waiting";
    case UrSession::Link::kConnecting: return "connecting";
    case UrSession::Link::kHandshake: return "handshake";
    case UrSession::Link::kReady: return "ready";
  }
  return "?";
}
const char* to_string(UrSession::Conn c) { return c == UrSession::Conn::kRtde ? "RTDE" : "dashboard"; }

UrSession::UrSession(UrSessionConfig config) : cfg_(std::move(config)) {
  rtde_.backoff = Backoff(cfg_.reconnect_min_us, cfg_.reconnect_max_us);
  dash_.backoff = Backoff(cfg_.reconnect_min_us, cfg_.reconnect_max_us);
  recompute_fault(0);
}

void UrSession::log(LogLevel level, std::string key, std::string text) {
  out_.push_back(Log{level, std::move(key), std::move(text)});
}

// ---------------------------------------------------------------- timers

UrSession::Actions UrSession::tick(TimeUs now, const RobotCommand& command) {
  command_ = command;
  for (const Conn c : {Conn::kRtde, Conn::kDashboard}) {
    Connection& k = conn(c);
    if (k.link == Link::kWaiting && now >= k.next_connect_mono) {
      k.link = Link::kConnecting;
      k.started_mono = now;
      k.status = "connecting";
      out_.push_back(Connect{c});
    } else if ((k.link == Link::kConnecting || k.link == Link::kHandshake) &&
               now - k.started_mono > cfg_.connect_timeout_us) {
      count(c == Conn::kRtde ? "rtde_timeouts" : "dashboard_timeouts");
      lose(c, std::string(k.link == Link::kConnecting ? "connect" : "handshake") + " timed out after " +
                  ms(cfg_.connect_timeout_us), now);
    }
  }
  if (rtde_.link == Link::kReady && last_data_mono_ && now - *last_data_mono_ > cfg_.data_timeout_us) {
    count("rtde_timeouts");
    lose(Conn::kRtde, "no data package for " + ms(now - *last_data_mono_) + " (timeout " + ms(cfg_.data_timeout_us) + ")",
         now);
  }
  if (in_flight_ && now - in_flight_since_mono_ > cfg_.dashboard_timeout_us) {
    count("dashboard_timeouts");
    lose(Conn::kDashboard, "no reply to '" + std::string(db::text(*in_flight_)) + "' in " + ms(cfg_.dashboard_timeout_us),
         now);
  }
  recompute_fault(now);
  apply(now);
  return take();
}

std::optional<TimeUs> UrSession::next_deadline_us() const {
  std::optional<TimeUs> t;
  const auto at = [&](TimeUs v) { t = t ? std::min(*t, v) : v; };
  for (const Connection* k : {&rtde_, &dash_}) {
    if (k->link == Link::kWaiting) at(k->next_connect_mono);
    if (k->link == Link::kConnecting || k->link == Link::kHandshake) at(k->started_mono + cfg_.connect_timeout_us + 1);
  }
  if (rtde_.link == Link::kReady && last_data_mono_) at(*last_data_mono_ + cfg_.data_timeout_us + 1);
  if (rtde_.link == Link::kReady && sent_slider_ && cfg_.slider_refresh_us > 0)
    at(sent_slider_mono_ + cfg_.slider_refresh_us);
  if (in_flight_) at(in_flight_since_mono_ + cfg_.dashboard_timeout_us + 1);
  if (stop_since_mono_ && data_fault_.empty()) at(*stop_since_mono_ + cfg_.stop_reaction_us + 1);
  return t;
}

// ---------------------------------------------------------------- connections

UrSession::Actions UrSession::on_connected(Conn c, TimeUs now) {
  Connection& k = conn(c);
  if (k.link != Link::kConnecting) return take();  // stale
  k.link = Link::kHandshake;
  k.started_mono = now;
  if (c == Conn::kRtde) {
    k.status = "RTDE handshake";
    framer_.reset();
    handshake_ = Handshake::kVersion;
    sent_slider_.reset();
    rtde_send(rtde::RequestProtocolVersion{rtde::kProtocolVersion}, "protocol version 2");
  } else {
    k.status = "waiting for the welcome line";
    lines_.reset();
    welcomed_ = false;
    in_flight_.reset();
  }
  recompute_fault(now);
  return take();
}

UrSession::Actions UrSession::on_disconnected(Conn c, const std::string& reason, TimeUs now) {
  if (conn(c).link != Link::kWaiting) lose(c, reason, now);
  recompute_fault(now);
  apply(now);
  return take();
}

void UrSession::lose(Conn c, const std::string& why, TimeUs now) {
  Connection& k = conn(c);
  const bool was_open = k.link == Link::kHandshake || k.link == Link::kReady;
  if (k.link == Link::kReady) count(c == Conn::kRtde ? "rtde_disconnects" : "dashboard_disconnects");
  if (k.link != Link::kWaiting) out_.push_back(Close{c, why});
  k.link = Link::kWaiting;
  k.next_connect_mono = k.backoff.failed(now);
  k.status = "lost: " + why;
  if (c == Conn::kRtde) {
    last_data_mono_.reset();
    sent_slider_.reset();
  } else {
    in_flight_.reset();
    welcomed_ = false;
  }
  log(LogLevel::kError, std::string(to_string(c)) + " lost",
      std::string(to_string(c)) + " " + (c == Conn::kRtde ? cfg_.rtde_endpoint : cfg_.dashboard_endpoint) + ": " +
          why + (was_open ? "" : " (not open)") + "; reconnecting in " + ms(k.next_connect_mono - now));
}

UrSession::Actions UrSession::on_bytes(Conn c, std::string_view bytes, TimeUs now) {
  if (conn(c).link != Link::kHandshake && conn(c).link != Link::kReady) return take();
  if (c == Conn::kRtde) {
    framer_.feed(bytes);
    while (auto e = framer_.next()) {
      if (const auto* err = std::get_if<rtde::FramingError>(&*e)) {
        count("rtde_framing_errors");
        lose(Conn::kRtde, "framing error: " + err->what, now);
        break;
      }
      on_rtde_frame(std::get<rtde::Frame>(*e), now);
      if (rtde_.link == Link::kWaiting) break;
    }
  } else {
    const auto before = lines_.oversize_lines();
    for (const auto& l : lines_.feed(bytes)) {
      on_dashboard_line(l, now);
      if (dash_.link == Link::kWaiting) break;
    }
    if (lines_.oversize_lines() > before) count("dashboard_oversize_lines", lines_.oversize_lines() - before);
  }
  recompute_fault(now);
  apply(now);
  return take();
}

// ---------------------------------------------------------------- RTDE

void UrSession::rtde_send(const rtde::ToController& p, std::string what) {
  out_.push_back(Send{Conn::kRtde, rtde::encode(p), std::move(what)});
}

void UrSession::on_rtde_frame(const rtde::Frame& f, TimeUs now) {
  auto decoded = rtde::decode_from_controller(f);
  if (const auto* e = std::get_if<rtde::DecodeError>(&decoded)) {
    count("rtde_decode_errors");
    log(LogLevel::kWarn, "rtde decode", cfg_.rtde_endpoint + ": bad package: " + e->what);
    if (rtde_.link == Link::kHandshake) lose(Conn::kRtde, "bad package during the handshake: " + e->what, now);
    return;
  }
  auto& p = std::get<rtde::FromController>(decoded);
  if (const auto* m = std::get_if<rtde::TextMessage>(&p)) {
    count("rtde_text_messages");
    log(m->level <= rtde::TextMessage::kError ? LogLevel::kError : LogLevel::kWarn, "rtde text",
        cfg_.rtde_endpoint + " says (" + m->source + "): " + m->message);
    return;
  }
  if (rtde_.link == Link::kReady) {
    if (const auto* d = std::get_if<rtde::DataPackage>(&p)) return on_data(*d, now);
    count("rtde_unexpected");
    return;
  }
  const auto fail = [&](std::string why) {
    setup_fault_ = why;
    count("rtde_setup_refused");
    lose(Conn::kRtde, why, now);
    rtde_.status = "setup refused, reconnecting";
  };
  switch (handshake_) {
    case Handshake::kVersion:
      if (const auto* r = std::get_if<rtde::ProtocolVersionReply>(&p)) {
        if (!r->accepted) return fail("the controller refused RTDE protocol version 2");
        handshake_ = Handshake::kControlVersion;
        return rtde_send(rtde::GetUrcontrolVersion{}, "controller version");
      }
      break;
    case Handshake::kControlVersion:
      if (const auto* v = std::get_if<rtde::UrcontrolVersion>(&p)) {
        version_ = *v;
        handshake_ = Handshake::kOutputs;
        log(LogLevel::kInfo, "", cfg_.rtde_endpoint + ": URControl " + std::to_string(v->major) + "." +
                                     std::to_string(v->minor) + "." + std::to_string(v->bugfix) + "-" +
                                     std::to_string(v->build));
        return rtde_send(rtde::SetupOutputs{cfg_.frequency_hz, ur::output_names()}, "output recipe");
      }
      break;
    case Handshake::kOutputs:
      if (const auto* r = std::get_if<rtde::SetupOutputsReply>(&p)) {
        auto rec = rtde::recipe_from_reply(ur::output_names(), r->recipe_id, r->types);
        if (auto* why = std::get_if<std::string>(&rec)) return fail("output recipe refused: " + *why);
        outputs_ = std::get<rtde::Recipe>(rec);
        if (outputs_.types != ur::output_types()) return fail("output recipe types differ from the expected ones");
        handshake_ = Handshake::kInputs;
        return rtde_send(rtde::SetupInputs{ur::input_names()}, "input recipe");
      }
      break;
    case Handshake::kInputs:
      if (const auto* r = std::get_if<rtde::SetupInputsReply>(&p)) {
        auto rec = rtde::recipe_from_reply(ur::input_names(), r->recipe_id, r->types);
        if (auto* why = std::get_if<std::string>(&rec)) {
          if (why->rfind(rtde::kInUse, 0) == 0)
            return fail("speed slider owned by another RTDE client (" + *why + ")");
          return fail("input recipe refused: " + *why);
        }
        inputs_ = std::get<rtde::Recipe>(rec);
        if (inputs_.types != ur::input_types()) return fail("input recipe types differ from the expected ones");
        handshake_ = Handshake::kStart;
        return rtde_send(rtde::Start{}, "start");
      }
      break;
    case Handshake::kStart:
      if (const auto* r = std::get_if<rtde::StartReply>(&p)) {
        if (!r->accepted) return fail("the controller refused to start the RTDE stream");
        rtde_.link = Link::kReady;
        rtde_.status = "streaming";
        rtde_.backoff.succeeded();
        setup_fault_.clear();
        data_fault_.clear();  // a new connection: the latched data faults are re-judged
        last_data_mono_ = now;
        out_.push_back(RequireFreshCommand{"new RTDE connection to " + cfg_.rtde_endpoint});
        // Until the caller's next tick brings the gate's (fresh) command, the old one must not play.
        command_ = RobotCommand{};
        command_.reason = "new RTDE connection: waiting for a fresh command";
        log(LogLevel::kInfo, "", cfg_.rtde_endpoint + ": RTDE streaming at " + fmt(cfg_.frequency_hz, 0) + " Hz");
        return;
      }
      break;
  }
  count("rtde_unexpected");  // e.g. a data package before START's reply
}

void UrSession::latch(std::string why) {
  if (!data_fault_.empty()) return;
  data_fault_ = std::move(why);
  count("data_faults");
}

bool UrSession::check_sample(const ur::ArmState& s) {
  if (!std::isfinite(s.timestamp_s) || !all_finite(s.actual_q) || !all_finite(s.actual_qd) ||
      !all_finite(s.actual_tcp_pose) || !all_finite(s.actual_tcp_speed) || !std::isfinite(s.speed_scaling) ||
      !std::isfinite(s.target_speed_fraction)) {
    count("nan_samples");
    latch("NaN in the controller's data");
    return false;
  }
  const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(s.actual_q.data(), 6);
  const Eigen::VectorXd qd = Eigen::Map<const Eigen::VectorXd>(s.actual_qd.data(), 6);
  const Eigen::Vector3d fk = tcp_position(cfg_.model, q);
  const Eigen::Vector3d reported =
      cfg_.model.base * Eigen::Vector3d(s.actual_tcp_pose[0], s.actual_tcp_pose[1], s.actual_tcp_pose[2]);
  const Eigen::Vector3d v_fk = translational_jacobian(cfg_.model, q, cfg_.model.tcp) * qd;
  const Eigen::Vector3d v_rep =
      cfg_.model.base.linear() * Eigen::Vector3d(s.actual_tcp_speed[0], s.actual_tcp_speed[1], s.actual_tcp_speed[2]);
  model_pos_err_m_ = (fk - reported).norm();
  model_speed_err_m_s_ = (v_fk - v_rep).norm();
  if (model_pos_err_m_ > cfg_.model_position_tolerance_m || model_speed_err_m_s_ > cfg_.model_speed_tolerance_m_s) {
    count("model_mismatches");
    latch("robot model does not match the arm: TCP position off by " + fmt(model_pos_err_m_) + " m (tolerance " +
          fmt(cfg_.model_position_tolerance_m) + "), TCP speed off by " + fmt(model_speed_err_m_s_) +
          " m/s (tolerance " + fmt(cfg_.model_speed_tolerance_m_s) + ")");
  }
  return true;
}

void UrSession::on_data(const rtde::DataPackage& d, TimeUs now) {
  auto values = rtde::decode_data(outputs_, d);
  if (const auto* e = std::get_if<rtde::DecodeError>(&values)) {
    count("rtde_decode_errors");
    log(LogLevel::kWarn, "rtde data", cfg_.rtde_endpoint + ": " + e->what);
    return;
  }
  auto arm = ur::arm_state_from(std::get<std::vector<rtde::Value>>(values));
  if (const auto* why = std::get_if<std::string>(&arm)) {
    count("rtde_decode_errors");
    log(LogLevel::kWarn, "rtde data", cfg_.rtde_endpoint + ": " + *why);
    return;
  }
  const ur::ArmState& s = std::get<ur::ArmState>(arm);
  count("data_packages");
  last_data_mono_ = now;
  last_arm_ = s;
  if (!check_sample(s)) return;  // NaN: nothing to publish from it

  const std::string stops = ur::describe_safety_stops(s.safety_status_bits & ur::kSafetyStopBits);
  safety_fault_ = stops.empty() ? "" : "arm safety system: " + stops;
  // The slider and pause must take the program out of PLAYING at speed within the budget.
  if (stop_since_mono_ && now - *stop_since_mono_ > cfg_.stop_reaction_us &&
      s.runtime_state == static_cast<std::uint32_t>(ur::RuntimeState::kPlaying) &&
      s.speed_scaling > 2.0 * cfg_.min_slider_fraction) {
    count("stop_not_obeyed");
    latch("arm still PLAYING at speed_scaling " + fmt(s.speed_scaling) + " " + ms(now - *stop_since_mono_) +
          " after STOP (budget " + ms(cfg_.stop_reaction_us) + ")");
  }
  recompute_fault(now);

  PublishState p;
  p.arm = s;
  p.controller_us = static_cast<TimeUs>(std::llround(s.timestamp_s * 1e6));
  p.sampled_mono_us = controller_clock_.update(p.controller_us, now);
  p.fault = fault_;
  robot_line::State& st = p.state;
  st.seq = ++seq_;
  st.time_s = s.timestamp_s;
  const Eigen::Vector3d xyz =
      cfg_.model.base * Eigen::Vector3d(s.actual_tcp_pose[0], s.actual_tcp_pose[1], s.actual_tcp_pose[2]);
  const Eigen::Vector3d rv(s.actual_tcp_pose[3], s.actual_tcp_pose[4], s.actual_tcp_pose[5]);
  const double angle = rv.norm();
  const Eigen::Matrix3d r_tool = angle > 0 ? Eigen::AngleAxisd(angle, rv / angle).toRotationMatrix()
                                           : Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d r = cfg_.model.base.linear() * r_tool;
  // R = Rz(yaw) Ry(pitch) Rx(roll)
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  const double roll = std::atan2(r(2, 1), r(2, 2));
  const double yaw = std::atan2(r(1, 0), r(0, 0));
  st.tcp_xyz_m = {xyz.x(), xyz.y(), xyz.z()};
  st.tcp_rpy_rad = {roll, pitch, yaw};
  st.joints.assign(s.actual_q.begin(), s.actual_q.end());
  st.speed_m_s = cfg_.programmed_speed_m_s;
  st.override = std::clamp(s.target_speed_fraction, 0.0, 1.0);
  st.motion = s.runtime_state != static_cast<std::uint32_t>(ur::RuntimeState::kPlaying) ? robot_line::Motion::kPaused
              : st.override < 1.0 - 1e-9                                              ? robot_line::Motion::kSlow
                                                                                      : robot_line::Motion::kRunning;
  out_.push_back(std::move(p));
}

// ---------------------------------------------------------------- dashboard

void UrSession::dash_send(db::Command c, TimeUs now) {
  in_flight_ = c;
  in_flight_since_mono_ = now;
  count(std::string("dashboard_sent_") + std::string(db::text(c) == "is in remote control" ? "remote_query" : db::text(c)));
  out_.push_back(Send{Conn::kDashboard, db::line(c), std::string(db::text(c))});
}

void UrSession::on_dashboard_line(std::string_view line, TimeUs now) {
  if (!welcomed_) {
    const auto w = db::classify_welcome(line);
    if (w.kind != db::ReplyKind::kWelcome) {
      count("dashboard_unexpected");
      return lose(Conn::kDashboard, "unexpected welcome line '" + w.text + "'", now);
    }
    welcomed_ = true;
    dash_.status = "asking 'is in remote control'";
    // e-Series: refuses every action in local control. Ready (and an earlier refusal
    // forgiven, so that it is retried) only once it says true.
    dash_send(db::Command::kIsInRemoteControl, now);
    return;
  }
  if (!in_flight_) {
    count("dashboard_unexpected");
    log(LogLevel::kWarn, "dash unexpected", cfg_.dashboard_endpoint + ": unrequested line '" + std::string(line) + "'");
    return;
  }
  const db::Command c = *in_flight_;
  in_flight_.reset();
  const db::Reply r = db::classify(c, line);
  const auto refuse = [&](std::string why) {
    count("dashboard_refusals");
    dash_fault_ = std::move(why);
    lose(Conn::kDashboard, dash_fault_, now);
    dash_.status = "refused, reconnecting";
  };
  if (r.kind == db::ReplyKind::kNotInRemote)
    return refuse("dashboard refused '" + std::string(db::text(c)) + "': not in remote control (" + r.text + ")");
  switch (c) {
    case db::Command::kIsInRemoteControl:
      if (r.kind == db::ReplyKind::kAnswer && r.value == "false")
        return refuse("the robot is not in remote control (dashboard: 'is in remote control' -> false)");
      if (r.kind == db::ReplyKind::kUnexpected)
        return refuse("unexpected answer to 'is in remote control': '" + r.text + "'");
      // true, or a CB3 that does not know the command (no local/remote mode there)
      dash_.link = Link::kReady;
      dash_.status = "connected";
      dash_fault_.clear();
      pause_wanted_ = true;  // the program's state is unknown: a STOP in force pauses again
      return;
    case db::Command::kPause: {
      if (r.kind == db::ReplyKind::kDone) {
        paused_by_us_ = true;
        dash_.backoff.succeeded();
        return;
      }
      // A pause fails when no program runs: harmless unless the arm says it is playing.
      const bool playing = !last_arm_ || last_arm_->runtime_state == static_cast<std::uint32_t>(ur::RuntimeState::kPlaying) ||
                           last_arm_->runtime_state == static_cast<std::uint32_t>(ur::RuntimeState::kResuming);
      if (r.kind == db::ReplyKind::kFailed && !playing) {
        count("dashboard_pause_not_running");
        return;
      }
      return refuse("dashboard refused 'pause': " + r.text);
    }
    case db::Command::kPlay:
      if (r.kind == db::ReplyKind::kDone) {
        paused_by_us_ = false;
        dash_.backoff.succeeded();
        return;
      }
      return refuse("dashboard refused 'play': " + r.text);
    default:
      if (r.kind == db::ReplyKind::kUnexpected) count("dashboard_unexpected");
      return;
  }
}

// ---------------------------------------------------------------- decisions

void UrSession::recompute_fault(TimeUs now) {
  (void)now;
  std::string f;
  const auto add = [&](const std::string& s) {
    if (!s.empty()) f += (f.empty() ? "" : "; ") + s;
  };
  if (rtde_.link != Link::kReady) add("RTDE " + cfg_.rtde_endpoint + " " + to_string(rtde_.link) + ": " + rtde_.status);
  add(setup_fault_);
  if (dash_.link != Link::kReady)
    add("dashboard " + cfg_.dashboard_endpoint + " " + to_string(dash_.link) + ": " + dash_.status);
  add(dash_fault_);
  add(safety_fault_);
  add(data_fault_);
  if (f != fault_) {
    if (!f.empty()) {
      count("faults");
      log(LogLevel::kError, "fault", "UR robot kept stopped: " + f);
    } else {
      log(LogLevel::kInfo, "", "UR robot fault cleared");
    }
    fault_ = std::move(f);
  }
}

void UrSession::apply(TimeUs now) {
  const bool stop = command_.op == CommandOp::kStop || !fault_.empty();
  if (stop && !stop_since_mono_) {
    stop_since_mono_ = now;
    pause_wanted_ = true;
  } else if (!stop) {
    stop_since_mono_.reset();
    pause_wanted_ = false;
  }
  if (dash_.link == Link::kReady && !in_flight_) {
    if (stop && pause_wanted_) {
      pause_wanted_ = false;
      dash_send(db::Command::kPause, now);
    } else if (!stop && paused_by_us_) {
      dash_send(db::Command::kPlay, now);
    }
  }
  if (rtde_.link != Link::kReady) return;
  // Until play succeeded, the slider stays at its minimum.
  const double slider = stop || paused_by_us_
                            ? cfg_.min_slider_fraction
                            : slider_fraction_for(command_, cfg_.programmed_speed_m_s, cfg_.min_slider_fraction);
  const bool same = sent_slider_ && *sent_slider_ == slider;
  const bool refresh_due = cfg_.slider_refresh_us > 0 && now - sent_slider_mono_ >= cfg_.slider_refresh_us;
  if (same && !refresh_due) return;
  auto d = rtde::encode_data(inputs_, ur::to_values(ur::SliderCommand{1, slider}));
  if (const auto* why = std::get_if<std::string>(&d)) {  // cannot happen with a checked recipe
    log(LogLevel::kError, "slider", "cannot encode the slider: " + *why);
    return;
  }
  sent_slider_ = slider;
  sent_slider_mono_ = now;
  count(same ? "slider_refreshes" : "slider_updates");
  rtde_send(std::get<rtde::DataPackage>(d), "slider " + fmt(slider));
}

HealthVerdict ur_health(const UrSession& s, const RobotCommand& command, const std::optional<std::string>& clock_skew) {
  if (!s.fault().empty()) return {HealthLevel::kError, s.fault()};
  if (clock_skew) return {HealthLevel::kWarn, *clock_skew + "; " + describe(command)};
  if (command.op == CommandOp::kStop &&
      (command.source == RobotCommand::Source::kWatchdog || command.source == RobotCommand::Source::kStartup))
    return {HealthLevel::kWarn, describe(command)};
  return {HealthLevel::kOk, describe(command)};
}

}  // namespace ssm::core::devices
