#include "ssm/common/signed_channel.hpp"

#include <spdlog/spdlog.h>

#include <cstdio>

namespace ssm::common {

SignedInput::SignedInput(std::string channel, InputAuth auth, HealthReporter* health, std::string metric_prefix)
    : channel_(std::move(channel)),
      auth_(std::move(auth)),
      macs_(core::prepare_keys(auth_.keys)),
      health_(health),
      prefix_(std::move(metric_prefix)),
      verifier_(core::ChannelPolicy{channel_, auth_.sender, auth_.max_age_us, auth_.max_future_us}),
      skew_(auth_.skew_window_us) {}

bool SignedInput::finish(const core::ChannelVerdict& v, const std::string& claimed_sender, core::TimeUs now_mono) {
  if (v.accepted) return true;
  if (health_) health_->count(prefix_ + "rejected_" + core::to_string(v.rejection));
  if (log_limit_.allow(now_mono)) {
    spdlog::warn("rogue message on {} rejected ({}): claimed sender '{}': {} ({} rejected on {} so far)", channel_,
                 core::to_string(v.rejection), claimed_sender, v.detail, verifier_.rejected_total(), channel_);
  }
  return false;
}

std::optional<std::string> SignedInput::skew_fault(core::TimeUs now_mono) const {
  const auto ahead = skew_.ahead_us(now_mono);
  if (!ahead || *ahead <= auth_.max_clock_skew_us) return std::nullopt;
  char buf[200];
  std::snprintf(buf, sizeof buf, "clock skew: sender '%.60s' on %.60s is %.3f s ahead of this host (bound %.3f s)",
                auth_.sender.c_str(), channel_.c_str(), core::us_to_s(*ahead), core::us_to_s(auth_.max_clock_skew_us));
  return std::string(buf);
}

std::string SignedInput::rogue_reason() const {
  const auto& last = verifier_.last_rejection();
  return "rogue input on " + channel_ + ": " + std::to_string(verifier_.rejected_total()) + " rejected (last: " +
         core::to_string(last.rejection) + ", claimed sender '" + verifier_.last_rejected_sender() + "': " +
         last.detail + ")";
}

void SignedInput::report(HealthReporter& health, core::TimeUs now_mono) const {
  const auto ahead = skew_.ahead_us(now_mono);
  health.set(prefix_ + "clock_ahead_ms", ahead ? core::us_to_s(*ahead) * 1e3 : 0.0);
  health.set(prefix_ + "accepted", static_cast<double>(verifier_.accepted()));
}

}  // namespace ssm::common
