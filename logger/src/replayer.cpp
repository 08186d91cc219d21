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
  // Like a restarted sender, the new seqs start above anything the senders
  // (or an earlier replay) used: the start-up time in us.
  if (opts_.resign_key) resigner_.emplace(*opts_.resign_key, clock_.now_utime());
}

core::TimeUs Replayer::due_us(std::size_t k) const {
  if (opts_.speed == 0) return t0_mono_;
  const double dt_us = static_cast<double>(reader_.index()[selected_[k]].utime - base_utime_) / opts_.speed;
  // A non-monotonic log has events "before" the first: play them at once.
  return t0_mono_ + static_cast<int64_t>(std::max(dt_us, 0.0));
}

std::optional<core::TimeUs> Replayer::step() {
  if (selected_.empty()) return std::nullopt;
  const core::TimeUs now = clock_.now_mono();
  const core::TimeUs now_utime = clock_.now_utime();
  if (!started_ || next_ >= selected_.size()) {
    if (started_ && !opts_.loop) return std::nullopt;
    if (started_) ++loops_;
    started_ = true;
    next_ = 0;
    t0_mono_ = now;
    t0_utime_ = now_utime;
    base_utime_ = reader_.index()[selected_.front()].utime;
  }
  const ReplayTimeMap time_map{base_utime_, t0_utime_, opts_.speed};
  constexpr std::size_t kMaxBatch = 2000;  // keeps signals and HEALTH responsive
  for (std::size_t n = 0; next_ < selected_.size() && n < kMaxBatch; ++n) {
    if (due_us(next_) > now) return due_us(next_);
    const EventView ev = reader_.event(selected_[next_]);
    lag_us_ = opts_.speed == 0 ? 0 : now - due_us(next_);
    const uint8_t* data = ev.data;
    std::size_t size = ev.size;
    if (resigner_) {
      switch (resigner_->resign(ev.data, ev.size, time_map, now_utime)) {
        case Resigner::Result::kResigned:
          data = resigner_->bytes().data();
          size = resigner_->bytes().size();
          ++resigned_;
          break;
        case Resigner::Result::kDecodeError: ++resign_errors_; break;
        case Resigner::Result::kNotSigned: break;
      }
    }
    if (lcm_.publish(out_channel_[reader_.index()[selected_[next_]].channel_id], data,
                     static_cast<unsigned int>(size)) != 0)
      ++publish_errors_;
    ++published_;
    published_bytes_ += size;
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
  if (resigner_) {
    health_.count("resigned", static_cast<double>(resigned_ - resigned_reported_));
    health_.count("resign_errors", static_cast<double>(resign_errors_ - resign_errors_reported_));
    resigned_reported_ = resigned_;
    resign_errors_reported_ = resign_errors_;
  }
  health_.set("selected_events", static_cast<double>(selected_.size()));
  health_.set("lag_ms", static_cast<double>(lag_us_) * 1e-3);
  health_.set("truncated_tail_bytes", static_cast<double>(reader_.truncated_tail_bytes()));
  if (publish_errors_ > 0)
    health_.set_level(ssm::health_t::LEVEL_ERROR, std::to_string(publish_errors_) + " publish errors");
  else if (resign_errors_ > 0)
    health_.set_level(ssm::health_t::LEVEL_WARN,
                      std::to_string(resign_errors_) + " signed-type messages did not decode (sent unchanged)");
  else if (reader_.truncated_tail_bytes() > 0)
    health_.set_level(ssm::health_t::LEVEL_WARN, "log ends in a cut-off event (ignored)");
  else
    health_.set_level(ssm::health_t::LEVEL_OK, "replaying " + reader_.path().filename().string());
  health_.set("loops", loops_);
  health_.set("position_s", next_ < selected_.size() && started_
                                ? core::us_to_s(reader_.index()[selected_[next_]].utime - reader_.start_utime())
                                : reader_.duration_s());
  health_.maybe_publish(clock_);
}

}  // namespace ssm::logger
