#pragma once
// The live tracker: subscribes to SCAN_<id> of every scanner of the cell,
// verifies every scan (common::SignedInput per channel: tag, sender, age
// window, sequence), converts the accepted scans' utimes onto this host's
// clock, feeds the engine with monotonic arrival times, and publishes signed
// TRACKS and OCCLUSION, and HEALTH. Rejected scans never reach the engine;
// while a scan channel is rogue (a rejection within auth.hold_s) or a
// scanner's clock is too far ahead, every TRACKS list is FAULT naming the
// channel. The loop is the caller's (run() or step() in tests).
#include <lcm/lcm-cpp.hpp>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ssm/common/clock.hpp"
#include "ssm/common/health.hpp"
#include "ssm/common/signed_channel.hpp"
#include "tracker_engine.hpp"

namespace ssm::tracker {

class TrackerApp {
 public:
  TrackerApp(lcm::LCM& lcm, const common::Clock& clock, const TrackerConfig& cfg,
             const core::Background& background, std::unique_ptr<core::Clusterer> clusterer);
  ~TrackerApp();

  // Handles messages for up to timeout_ms, then polls the engine and HEALTH.
  void step(int timeout_ms);
  // Until shutdown_requested().
  int run();
  const TrackerEngine& engine() const { return engine_; }
  // The verifier of scanner `i` (cell order).
  const common::SignedInput& scan_input(std::size_t i) const { return *inputs_.at(i); }

 private:
  void on_message(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
  // Sets the engine's input fault from the channels' state at now_mono.
  void update_input_fault(core::TimeUs now_mono);
  void flush();
  void update_health(core::TimeUs now_mono);

  lcm::LCM& lcm_;
  const common::Clock& clock_;
  TrackerConfig cfg_;
  TrackerEngine engine_;
  common::HealthReporter health_;
  common::MessageSigner signer_;
  std::vector<std::unique_ptr<common::SignedInput>> inputs_;   // by scanner index
  std::map<std::string, std::size_t> input_of_channel_;
  core::DurationUs hold_us_;
  EngineOutput out_;
  std::vector<lcm::Subscription*> subs_;
  std::map<std::string, double> reported_;
};

// The scan channels' verifiers of a config (shared with background recording).
std::vector<std::unique_ptr<common::SignedInput>> make_scan_inputs(const TrackerConfig& cfg,
                                                                   common::HealthReporter* health);

// What is wrong with the scan inputs at now_mono (rogue within hold_us, clock
// skew), "; "-joined, or nothing.
std::optional<std::string> scan_input_fault(const std::vector<std::unique_ptr<common::SignedInput>>& inputs,
                                            core::TimeUs now_mono, core::DurationUs hold_us);

}  // namespace ssm::tracker
