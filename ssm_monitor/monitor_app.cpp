#include "ssm_monitor/monitor_app.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>

#include "ssm/common/lcm_decode.hpp"
#include "ssm/common/command_codec.hpp"
#include "ssm/core/safety/command_gate.hpp"
#include "ssm/health_t.hpp"
#include "ssm_monitor/lcm_convert.hpp"

namespace ssm::monitor {

MonitorApp::MonitorApp(lcm::LCM& lcm, const common::Clock& clock, MonitorSettings settings)
    : lcm_(lcm),
      clock_(clock),
      s_(std::move(settings)),
      health_(lcm, "ssm_monitor", s_.channels.tracks, s_.health_rate_hz, s_.channels.health),
      // Sequence numbers start at the start-up time in us: a restarted monitor
      // continues above every seq it sent before (it sends far fewer than 1e6
      // commands per second), so the bridge's replay check never refuses it.
      signer_(s_.sender, s_.key, clock_.now_utime()),
      tracks_(s_.channels.tracks, s_.tracks_auth, &health_, "tracks"),
      robot_(s_.channels.robot_circles, s_.robot_auth, &health_, "robot"),
      occlusion_(s_.channels.occlusion, s_.occlusion_auth, &health_, "occlusion") {
  subscriptions_.push_back(lcm_.subscribe(s_.channels.tracks, &MonitorApp::on_tracks, this));
  subscriptions_.push_back(lcm_.subscribe(s_.channels.robot_circles, &MonitorApp::on_robot, this));
  if (core::needs_occlusion(s_.decision))
    subscriptions_.push_back(lcm_.subscribe(s_.channels.occlusion, &MonitorApp::on_occlusion, this));
  spdlog::info("ssm_monitor: mode {}, tracks '{}' from '{}', robot '{}' from '{}', occlusion '{}' from '{}' "
               "(policy {}), sender '{}', heartbeat {} ms",
               core::to_string(s_.decision.mode), s_.channels.tracks, s_.tracks_auth.sender,
               s_.channels.robot_circles, s_.robot_auth.sender, s_.channels.occlusion, s_.occlusion_auth.sender,
               core::to_string(s_.decision.occlusion_policy), s_.sender, s_.heartbeat_period_us() / 1000);
  decide_now("init");
}

MonitorApp::~MonitorApp() {
  for (lcm::Subscription* sub : subscriptions_) lcm_.unsubscribe(sub);
}

// ---------------------------------------------------------------- main loop

void MonitorApp::spin_once(int max_wait_ms) {
  if (lcm_.handleTimeout(wait_ms(clock_.now_mono(), max_wait_ms)) > 0) {
    // Drain what is queued (bounded, so the timers still run).
    for (int i = 0; i < 64 && lcm_.handleTimeout(0) > 0; ++i) {}
  }
  tick();
}

int MonitorApp::wait_ms(TimeUs now_mono, int max_wait_ms) const {
  TimeUs next = std::min(last_decision_mono_ + s_.decision_period_us(), next_heartbeat_mono_);
  const TimeUs wait_us = std::clamp<TimeUs>(next - now_mono, 0, static_cast<TimeUs>(max_wait_ms) * 1000);
  return static_cast<int>((wait_us + 999) / 1000);
}

void MonitorApp::tick() {
  if (clock_.now_mono() - last_decision_mono_ >= s_.decision_period_us()) decide_now("timer");
  const TimeUs now = clock_.now_mono();
  if (last_tick_mono_ != 0) tick_gap_max_us_ = std::max(tick_gap_max_us_, now - last_tick_mono_);
  last_tick_mono_ = now;
  if (now >= next_heartbeat_mono_) {
    heartbeat_late_max_us_ = std::max(heartbeat_late_max_us_, now - next_heartbeat_mono_);
    health_.count("heartbeats");
    publish_command(clock_.now_utime(), now);
  }
  update_health(now);
}

// ---------------------------------------------------------------- inputs

template <typename Msg>
std::optional<core::TimeUs> MonitorApp::admit(common::SignedInput& in, const lcm::ReceiveBuffer* rbuf,
                                              const Msg& msg) {
  const TimeUs now_utime = clock_.now_utime(), now_mono = clock_.now_mono();
  if (!in.accept(rbuf->data, rbuf->data_size, msg, now_utime, now_mono)) {
    decide_now("rogue");  // STOP at once, not at the next timer
    return std::nullopt;
  }
  // Age at arrival from the two epoch clocks, corrected by the sender's skew
  // estimate; from here on the data ages on the monotonic clock.
  const core::DurationUs age_at_arrival_us = now_utime - in.to_local(msg.utime, now_mono);
  return now_mono - age_at_arrival_us;
}

template <typename Msg, typename Input>
void MonitorApp::on_input(const lcm::ReceiveBuffer* rbuf, const std::string& channel, Slot<Input>& slot) {
  Msg msg;
  if (!common::decode_lcm(msg, rbuf->data, rbuf->data_size)) {
    health_.count("decode_errors");
    if (log_limit_.allow(slot.name, clock_.now_mono()))
      spdlog::warn("{}: cannot decode {} ({} bytes): ignored, the held data ages", channel, Msg::getTypeName(),
                   rbuf->data_size);
    return;
  }
  health_.count(slot.received);
  const auto mono_utime = admit(slot.in, rbuf, msg);
  if (!mono_utime) return;
  if (!slot.latest.offer(*mono_utime, [&] { return from_lcm(msg); })) {
    health_.count(slot.out_of_order);
    return;
  }
  decide_now(slot.name.c_str());
}

void MonitorApp::on_tracks(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
  on_input<ssm::track_list_t>(rbuf, channel, tracks_);
}
void MonitorApp::on_robot(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
  on_input<ssm::robot_circles_t>(rbuf, channel, robot_);
}
void MonitorApp::on_occlusion(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
  on_input<ssm::occlusion_map_t>(rbuf, channel, occlusion_);
}

// ---------------------------------------------------------------- decision and outputs

void MonitorApp::collect_channel_faults(TimeUs now_mono) {
  channel_faults_.clear();
  rogue_inputs_.clear();
  rogue_input_count_ = 0;
  const core::DurationUs hold_us = core::s_to_us(s_.decision.hold_time_s);
  common::SignedInput* inputs[] = {&tracks_.in, &robot_.in, &occlusion_.in};
  for (common::SignedInput* in : inputs) {
    if (in == &occlusion_.in && !core::needs_occlusion(s_.decision)) continue;
    if (in->rogue(now_mono, hold_us)) {
      channel_faults_.push_back(in->rogue_reason());
      rogue_inputs_ += (rogue_inputs_.empty() ? "" : ",") + in->channel();
      ++rogue_input_count_;
    } else if (auto skew = in->skew_fault(now_mono)) {
      channel_faults_.push_back(*skew);
    }
  }
}

void MonitorApp::decide_now(const char* trigger) {
  const TimeUs now = clock_.now_mono();
  collect_channel_faults(now);
  const core::MonitorInputs in{tracks_.latest.get(), robot_.latest.get(), occlusion_.latest.get(),
                               channel_faults_};
  const auto t0 = std::chrono::steady_clock::now();
  state_ = core::decide(s_.decision, in, now, state_, decision_);
  const auto ns =
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t0).count();
  decision_time_max_ns_ = std::max<std::int64_t>(decision_time_max_ns_, ns);
  ++decisions_;
  last_decision_mono_ = now;
  health_.count("decisions");

  // Outputs first, then the log line: a write to the log file must not delay a command.
  const TimeUs now_utime = clock_.now_utime();
  const bool changed = !command_sent_ || !(decision_.command == sent_);
  if (changed) {
    health_.count("command_changes");
    publish_command(now_utime, now);
  }
  if (s_.publish_status) {
    ssm::ssm_status_t st = to_lcm(decision_, s_.decision.mode, now_utime);
    st.rogue_inputs = rogue_inputs_;
    lcm_.publish(s_.channels.status, &st);
  }
  if (changed) {
    spdlog::info("ssm_monitor: {} ({}: {})", core::to_string(decision_.command.op), trigger, decision_.reason);
  } else if (decision_.failsafe && decision_.reason != last_reason_logged_ && log_limit_.allow("failsafe", now)) {
    spdlog::warn("ssm_monitor: {}", decision_.reason);
    last_reason_logged_ = decision_.reason;
  }
}

void MonitorApp::publish_command(TimeUs now_utime, TimeUs now_mono) {
  core::CommandFields c;
  c.utime = now_utime;
  c.sender = s_.sender;
  c.op = decision_.command.op;
  c.speed_limit_m_s = c.op == core::CommandOp::kSlow ? decision_.command.limit_m_s : 0.0;
  c.reason = decision_.reason;
  c.object_id = decision_.object_id;
  c.robot_circle = decision_.robot_circle;
  ssm::ssm_command_t msg = common::encode_command(c);
  signer_.publish(lcm_, s_.channels.command, msg, now_utime);
  c.seq = msg.sender_seq;
  last_command_ = std::move(c);
  sent_ = decision_.command;
  command_sent_ = true;
  ++commands_published_;
  health_.count("commands_published");
  next_heartbeat_mono_ = now_mono + s_.heartbeat_period_us();
}

void MonitorApp::publish_shutdown_stop() {
  decision_.command = decision_.target = {core::CommandOp::kStop, 0.0};
  decision_.reason = "stop: ssm_monitor shutting down";
  decision_.object_id = -1;
  decision_.robot_circle.clear();
  publish_command(clock_.now_utime(), clock_.now_mono());
}

void MonitorApp::update_health(TimeUs now) {
  tracks_.in.report(health_, now);
  robot_.in.report(health_, now);
  if (core::needs_occlusion(s_.decision)) occlusion_.in.report(health_, now);
  health_.set("rogue_inputs", static_cast<double>(rogue_input_count_));
  const auto& a = decision_.ages;
  health_.set("tracks_age_s", a.tracks_s);
  health_.set("robot_age_s", a.robot_s);
  health_.set("occlusion_age_s", a.occlusion_s);
  health_.set("state", static_cast<double>(decision_.command.op));
  health_.set("speed_limit_m_s", decision_.command.op == core::CommandOp::kSlow ? decision_.command.limit_m_s : 0.0);
  health_.set("min_margin_m", decision_.min_margin_m);
  health_.set("pairs", static_cast<double>(decision_.pairs.size()));
  health_.set("decision_time_max_us", static_cast<double>(decision_time_max_ns_) / 1000.0);
  if (decision_.failsafe)
    health_.set_level(ssm::health_t::LEVEL_WARN, decision_.reason);
  else
    health_.set_level(ssm::health_t::LEVEL_OK, core::to_string(decision_.command.op));
  health_.set("heartbeat_late_max_ms", core::us_to_s(heartbeat_late_max_us_) * 1e3);
  health_.set("loop_gap_max_ms", core::us_to_s(tick_gap_max_us_) * 1e3);
  if (!rogue_inputs_.empty()) health_.set_level(ssm::health_t::LEVEL_ERROR, decision_.reason);
  if (health_.maybe_publish(clock_)) {
    decision_time_max_ns_ = 0;
    heartbeat_late_max_us_ = tick_gap_max_us_ = 0;
  }
}

}  // namespace ssm::monitor
