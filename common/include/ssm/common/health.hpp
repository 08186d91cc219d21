#pragma once
// HEALTH publishing: named counters and gauges, sent at a fixed rate (1-10 Hz).
// Counters also yield rates over the last publish interval ("<name>_rate_hz").
#include <lcm/lcm-cpp.hpp>

#include <map>
#include <string>

#include "ssm/common/clock.hpp"
#include "ssm/core/base/time.hpp"
#include "ssm/health_t.hpp"

namespace ssm::common {

class HealthReporter {
 public:
  HealthReporter(lcm::LCM& lcm, std::string process, std::string instance,
                 double rate_hz = 2.0, std::string channel = "HEALTH");

  void count(const std::string& name, double n = 1.0) { counters_[name] += n; }
  void set(const std::string& name, double value) { gauges_[name] = value; }
  double counter(const std::string& name) const;
  void set_level(int8_t level, std::string text);  // health_t::LEVEL_*

  // Publishes when the interval has passed on the monotonic clock (stamped
  // with the wall clock); returns true when it did.
  bool maybe_publish(const Clock& clock) { return maybe_publish(clock.now_utime(), clock.now_mono()); }
  bool maybe_publish(core::TimeUs now_utime, core::TimeUs now_mono);
  // One timeline for both (tests).
  bool maybe_publish(core::TimeUs now_us) { return maybe_publish(now_us, now_us); }
  void publish(core::TimeUs now_utime, core::TimeUs now_mono);
  void publish(core::TimeUs now_us) { publish(now_us, now_us); }
  ssm::health_t snapshot(core::TimeUs now_utime, core::TimeUs now_mono);
  ssm::health_t snapshot(core::TimeUs now_us) { return snapshot(now_us, now_us); }

 private:
  lcm::LCM& lcm_;
  std::string process_, instance_, channel_;
  core::DurationUs period_us_;
  core::TimeUs last_publish_mono_ = 0;
  bool published_ = false;
  std::map<std::string, double> counters_, gauges_, counters_at_last_;
  int8_t level_ = ssm::health_t::LEVEL_OK;
  std::string text_ = "ok";
};

}  // namespace ssm::common
