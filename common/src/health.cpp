#include "ssm/common/health.hpp"

#include <algorithm>

namespace ssm::common {

HealthReporter::HealthReporter(lcm::LCM& lcm, std::string process, std::string instance,
                               double rate_hz, std::string channel)
    : lcm_(lcm),
      process_(std::move(process)),
      instance_(std::move(instance)),
      channel_(std::move(channel)),
      period_us_(static_cast<core::DurationUs>(1e6 / std::clamp(rate_hz, 1.0, 10.0))) {}

double HealthReporter::counter(const std::string& name) const {
  const auto it = counters_.find(name);
  return it == counters_.end() ? 0.0 : it->second;
}

void HealthReporter::set_level(int8_t level, std::string text) {
  level_ = level;
  text_ = std::move(text);
}

bool HealthReporter::maybe_publish(core::TimeUs now_utime, core::TimeUs now_mono) {
  if (published_ && now_mono - last_publish_mono_ < period_us_) return false;
  publish(now_utime, now_mono);
  return true;
}

ssm::health_t HealthReporter::snapshot(core::TimeUs now_utime, core::TimeUs now_mono) {
  ssm::health_t h;
  h.utime = now_utime;
  h.process = process_;
  h.instance = instance_;
  h.level = level_;
  h.status_text = text_;
  const double dt_s = published_ ? core::us_to_s(now_mono - last_publish_mono_) : 0.0;
  for (const auto& [name, value] : counters_) {
    h.metric_names.push_back(name);
    h.metric_values.push_back(value);
    h.metric_names.push_back(name + "_rate_hz");
    h.metric_values.push_back(dt_s > 0 ? (value - counters_at_last_[name]) / dt_s : 0.0);
  }
  for (const auto& [name, value] : gauges_) {
    h.metric_names.push_back(name);
    h.metric_values.push_back(value);
  }
  h.nmetrics = static_cast<int32_t>(h.metric_names.size());
  return h;
}

void HealthReporter::publish(core::TimeUs now_utime, core::TimeUs now_mono) {
  const ssm::health_t h = snapshot(now_utime, now_mono);
  lcm_.publish(channel_, &h);
  counters_at_last_ = counters_;
  last_publish_mono_ = now_mono;
  published_ = true;
}

}  // namespace ssm::common
