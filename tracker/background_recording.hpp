#pragma once
// tracker --record-background FILE --frames N: records the empty cell from the
// live SCAN_<id> channels (nearest echo per beam over N scans of every
// scanner), writes FILE with the scanner geometry, exits 0. Scans that fail
// verification (the same scans:/auth: as tracking) are rejected and counted
// like bad scans (failed checks, repeated stamps): none enters the
// background. Publishes HEALTH; the timeout runs on the monotonic clock.
#include <lcm/lcm-cpp.hpp>

#include <filesystem>
#include <map>
#include <memory>
#include <vector>

#include "ssm/common/clock.hpp"
#include "ssm/common/health.hpp"
#include "ssm/common/signed_channel.hpp"
#include "ssm/core/tracking/background.hpp"
#include "tracker_config.hpp"

namespace ssm::tracker {

class BackgroundRecording {
 public:
  BackgroundRecording(lcm::LCM& lcm, const common::Clock& clock, const TrackerConfig& cfg, int frames);
  ~BackgroundRecording();
  bool done() const { return recorder_.min_frames() >= frames_; }
  void step(int timeout_ms);
  // Records until done (then saves FILE, returns 0), the timeout, or a signal (returns 1).
  int run(const std::filesystem::path& file);
  const core::BackgroundRecorder& recorder() const { return recorder_; }
  double rejected() const { return rejected_; }

 private:
  void on_message(const lcm::ReceiveBuffer* rbuf, const std::string& channel);

  lcm::LCM& lcm_;
  const common::Clock& clock_;
  TrackerConfig cfg_;
  int frames_;
  core::BackgroundRecorder recorder_;
  common::HealthReporter health_;
  std::vector<std::unique_ptr<common::SignedInput>> inputs_;   // by scanner index
  std::vector<lcm::Subscription*> subs_;
  std::map<std::string, core::TimeUs> last_stamp_;
  double rejected_ = 0;
};

}  // namespace ssm::tracker
