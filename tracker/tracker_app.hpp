#pragma once
// The live tracker: subscribes to SCAN_<id> of every scanner of the cell,
// feeds the engine with arrival times from the clock, publishes TRACKS,
// OCCLUSION and HEALTH. The loop is the caller's (run() or step() in tests).
#include <lcm/lcm-cpp.hpp>

#include <memory>

#include "ssm/common/clock.hpp"
#include "ssm/common/health.hpp"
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

 private:
  void on_message(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
  void flush();
  void update_health(core::TimeUs now_us);

  lcm::LCM& lcm_;
  const common::Clock& clock_;
  TrackerConfig cfg_;
  TrackerEngine engine_;
  common::HealthReporter health_;
  EngineOutput out_;
  std::vector<lcm::Subscription*> subs_;
  std::map<std::string, double> reported_;
};

}  // namespace ssm::tracker
