#include "ssm/logger/replayer.hpp"

#include <cmath>
#include <stdexcept>

namespace ssm::logger {

Replayer::Replayer(lcm::LCM& lcm, const common::Clock& clock, const LogReader& reader, ReplayOptions options)
    : lcm_(lcm),
      clock_(clock),
      reader_(reader),
      opts_(std::move(options)),
      remap_(opts_.remap),
      health_(lcm, "ssm_replay", reader.path().filename().string(), opts_.health_rate_hz) {
  if (!(opts_.speed >= 0) || std::isinf(opts_.speed))
    throw std::invalid_argument("--speed must be >= 0 (0 = as fast as possible), got " + std::to_string(opts_.speed));
  if (!(opts_.start_s >= 0)) throw std::invalid_argument("--start must be >= 0 s");
  if (!(opts_.end_s >= opts_.start_s)) throw std::invalid_argument("--end must be >= --start");
  const ChannelFilter filter(opts_.channels, opts_.exclude);
  selected_ = select_events(reader_, opts_.start_s, opts_.end_s, filter);
  for (const std::string& c : reader_.channels()) out_channel_.push_back(remap_.apply(c));
}

core::TimeUs Replayer::due_us(std::size_t k) const {
  if (opts_.speed == 0) return t0_us_;
  const double dt_us = static_cast<double>(reader_.index()[selected_[k]].utime - base_utime_) / opts_.speed;
  // A non-monotonic log has events "before" the first: play them at once.
  return t0_us_ + static_cast<int64_t>(std::max(dt_us, 0.0));
}

std::optional<core::TimeUs> Replayer::step() {
  if (selected_.empty()) return std::nullopt;
  const core::TimeUs now = clock_.now_utime();
  if (!started_ || next_ >= selected_.size()) {
    if (started_ && !opts_.loop) return std::nullopt;
    if (started_) ++loops_;
    started_ = true;
    next_ = 0;
    t0_us_ = now;
    base_utime_ = reader_.index()[selected_.front()].utime;
  }
  constexpr std::size_t kMaxBatch = 2000;  // keeps signals and HEALTH responsive
  for (std::size_t n = 0; next_ < selected_.size() && n < kMaxBatch; ++n) {
    if (due_us(next_) > now) return due_us(next_);
    const EventView ev = reader_.event(selected_[next_]);
    lag_us_ = opts_.speed == 0 ? 0 : now - due_us(next_);
    if (lcm_.publish(out_channel_[reader_.index()[selected_[next_]].channel_id], ev.data,
                     static_cast<unsigned int>(ev.size)) != 0)
      ++publish_errors_;
    ++published_;
    published_bytes_ += ev.size;
    ++next_;
  }
  if (next_ < selected_.size()) return now;
  return opts_.loop ? std::optional<core::TimeUs>(now) : std::nullopt;
}

void Replayer::publish_health() {
  health_.count("published", static_cast<double>(published_ - published_reported_));
  health_.count("published_bytes", static_cast<double>(published_bytes_ - bytes_reported_));
  health_.count("publish_errors", static_cast<double>(publish_errors_ - errors_reported_));
  published_reported_ = published_;
  bytes_reported_ = published_bytes_;
  errors_reported_ = publish_errors_;
  health_.set("selected_events", static_cast<double>(selected_.size()));
  health_.set("lag_ms", static_cast<double>(lag_us_) * 1e-3);
  health_.set("truncated_tail_bytes", static_cast<double>(reader_.truncated_tail_bytes()));
  if (publish_errors_ > 0)
    health_.set_level(ssm::health_t::LEVEL_ERROR, std::to_string(publish_errors_) + " publish errors");
  else if (reader_.truncated_tail_bytes() > 0)
    health_.set_level(ssm::health_t::LEVEL_WARN, "log ends in a cut-off event (ignored)");
  else
    health_.set_level(ssm::health_t::LEVEL_OK, "replaying " + reader_.path().filename().string());
  health_.set("loops", loops_);
  health_.set("position_s", next_ < selected_.size() && started_
                                ? core::us_to_s(reader_.index()[selected_[next_]].utime - reader_.start_utime())
                                : reader_.duration_s());
  health_.maybe_publish(clock_.now_utime());
}

}  // namespace ssm::logger
