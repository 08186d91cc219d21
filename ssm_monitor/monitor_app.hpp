#pragma once
// The ssm_monitor process logic: TRACKS, ROBOT_CIRCLES and OCCLUSION in; a
// decision (core::decide) on every new input and on a short timer (so that
// staleness and the end of a hold time are noticed without input); the signed
// SSM_COMMAND on every change and as a heartbeat; SSM_STATUS for every
// decision; HEALTH. Time comes from the Clock; the math is in core/.
#include <lcm/lcm-cpp.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ssm/common/clock.hpp"
#include "ssm/common/health.hpp"
#include "ssm/common/signed_channel.hpp"
#include "ssm/core/base/log_rate_limit.hpp"
#include "ssm/core/safety/command_gate.hpp"
#include "ssm/core/safety/latest_input.hpp"
#include "ssm/core/safety/monitor_decision.hpp"
#include "ssm_monitor/monitor_settings.hpp"

namespace ssm::monitor {

class MonitorApp {
 public:
  // Decides once (STOP: no input yet) and publishes that STOP at once.
  MonitorApp(lcm::LCM& lcm, const common::Clock& clock, MonitorSettings settings);
  ~MonitorApp();  // unsubscribes: LCM must not call into a destroyed app
  MonitorApp(const MonitorApp&) = delete;
  MonitorApp& operator=(const MonitorApp&) = delete;

  // Waits up to max_wait_ms (less when a timer is due) for LCM messages,
  // handles them (each one decides), then runs the timers. The main loop.
  void spin_once(int max_wait_ms);
  // Timers at the clock's time: decision when none for decision_period,
  // heartbeat, HEALTH.
  void tick();
  // A last signed STOP (clean shutdown): the bridge stops at once instead of
  // after its watchdog timeout.
  void publish_shutdown_stop();

  const core::Decision& decision() const { return decision_; }
  const core::CommandFields& last_command() const { return last_command_; }
  std::int64_t commands_published() const { return commands_published_; }
  std::int64_t decisions() const { return decisions_; }
  common::HealthReporter& health() { return health_; }
  // Channels under attack at the last decision, comma-separated ("" when none).
  const std::string& rogue_inputs() const { return rogue_inputs_; }
  const MonitorSettings& settings() const { return s_; }

 private:
  using TimeUs = core::TimeUs;
  // One input channel: its verifier and the newest accepted data.
  template <class Input>
  struct Slot {
    // `name` e.g. "tracks": HEALTH tracks_received, tracks_out_of_order, tracks_rejected_<reason>.
    Slot(const std::string& channel, const common::InputAuth& auth, common::HealthReporter* health,
         const std::string& name)
        : in(channel, auth, health, name + "_"), name(name), received(name + "_received"),
          out_of_order(name + "_out_of_order") {}
    common::SignedInput in;
    core::LatestInput<Input> latest;  // utime on the monotonic timeline
    std::string name, received, out_of_order;
  };
  void on_tracks(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
  void on_robot(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
  void on_occlusion(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
  // Decodes, authenticates and keeps a message unless it is older than the
  // one held (counted), then decides.
  template <typename Msg, typename Input>
  void on_input(const lcm::ReceiveBuffer* rbuf, const std::string& channel, Slot<Input>& slot);
  // Authenticates a decoded input; on acceptance returns its utime on the
  // monotonic timeline (docs/time.md). A rejection decides at once (STOP).
  template <typename Msg>
  std::optional<TimeUs> admit(common::SignedInput& in, const lcm::ReceiveBuffer* rbuf, const Msg& msg);
  // Channel faults (rogue, clock skew) at now_mono into channel_faults_ / rogue_inputs_.
  void collect_channel_faults(TimeUs now_mono);
  // Decides now; publishes the command when op or limit changed, and the status.
  // Every interval is on the monotonic clock; utime stamps the outputs.
  void decide_now(const char* trigger);
  void publish_command(TimeUs now_utime, TimeUs now_mono);
  void update_health(TimeUs now_mono);
  int wait_ms(TimeUs now_mono, int max_wait_ms) const;

  lcm::LCM& lcm_;
  const common::Clock& clock_;
  MonitorSettings s_;
  common::HealthReporter health_;
  std::vector<lcm::Subscription*> subscriptions_;
  common::MessageSigner signer_;
  Slot<core::TracksInput> tracks_;
  Slot<core::RobotInput> robot_;
  Slot<core::OcclusionInput> occlusion_;
  std::vector<std::string> channel_faults_;
  std::string rogue_inputs_;
  int rogue_input_count_ = 0;

  core::MonitorState state_;
  core::Decision decision_;
  std::string last_reason_logged_;
  TimeUs last_decision_mono_ = 0;
  TimeUs next_heartbeat_mono_ = 0;
  core::CommandFields last_command_;
  core::SpeedDecision sent_;         // op and limit of the last command published
  bool command_sent_ = false;
  std::int64_t commands_published_ = 0;
  std::int64_t decisions_ = 0;
  std::int64_t decision_time_max_ns_ = 0;
  TimeUs last_tick_mono_ = 0;
  core::DurationUs tick_gap_max_us_ = 0;        // longest time between loop turns (HEALTH)
  core::DurationUs heartbeat_late_max_us_ = 0;  // heartbeat published this late at most (HEALTH)
  core::LogRateLimit log_limit_;                // decode errors, repeated fail-safe reasons
};

}  // namespace ssm::monitor
