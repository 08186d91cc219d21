#pragma once
// Signing and verifying the safety channels over LCM (docs/authentication.md).
// Every signed type (laser_scan_t, track_list_t, occlusion_map_t,
// robot_state_t, robot_circles_t, ssm_command_t) ends with the trailer
// `sender, sender_seq, sent_utime, auth_tag[32]`; the tag is HMAC-SHA256 over
// the message's LCM encoding with the tag zeroed (core/base/message_auth.hpp).
//
// - MessageSigner: fills the trailer, encodes once, signs the bytes in place
//   and publishes them as they are (no second encoding).
// - SignedInput: one input channel of a consumer. Checks the tag on the bytes
//   received, then sender, age window and sequence (core::ChannelVerifier);
//   counts every rejection in HEALTH ("<prefix>rejected_<reason>"), logs at
//   most once a second per channel a line with the word "rogue"; estimates the
//   sender's clock offset (core::ClockSkewEstimator) and converts its utimes
//   onto our clock.
#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <cstdint>
#include <iterator>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "ssm/common/clock.hpp"
#include "ssm/common/health.hpp"
#include "ssm/core/base/channel_auth.hpp"
#include "ssm/core/base/clock_skew.hpp"
#include "ssm/core/base/log_rate_limit.hpp"
#include "ssm/core/base/message_auth.hpp"

namespace ssm::common {

// Encodes `msg` (trailer already filled, tag ignored) and signs the bytes.
template <typename Msg>
void encode_signed(Msg& msg, core::MacKey& key, std::vector<std::uint8_t>& out) {
  std::fill(std::begin(msg.auth_tag), std::end(msg.auth_tag), std::uint8_t{0});
  const int n = msg.getEncodedSize();
  out.resize(static_cast<std::size_t>(n));
  msg.encode(out.data(), 0, n);
  key.sign_encoding(out);
  std::copy(out.end() - static_cast<std::ptrdiff_t>(core::kAuthTagBytes), out.end(), std::begin(msg.auth_tag));
}
template <typename Msg>
void encode_signed(Msg& msg, const core::AuthKey& key, std::vector<std::uint8_t>& out) {
  core::MacKey mac(key);
  encode_signed(msg, mac, out);
}

// Checks the tag at the end of an encoded message against the keys.
inline core::TagCheck check_bytes(const void* data, std::size_t size, std::span<core::MacKey> keys) {
  return core::check_encoding({static_cast<const std::uint8_t*>(data), size}, keys);
}
inline core::TagCheck check_bytes(const void* data, std::size_t size, std::span<const core::AuthKey> keys) {
  return core::check_encoding({static_cast<const std::uint8_t*>(data), size}, keys);
}

class MessageSigner {
 public:
  // `first_seq`: a restarted sender must continue above its old numbers, so
  // callers pass their start-up time in us (far fewer than 1e6 messages a second).
  MessageSigner(std::string sender, core::AuthKey key, std::int64_t first_seq)
      : sender_(std::move(sender)), key_(key), seq_(first_seq) {}

  // Fills the trailer (sender, next seq, sent_utime = now_utime), signs and publishes.
  template <typename Msg>
  void publish(lcm::LCM& lcm, const std::string& channel, Msg& msg, core::TimeUs now_utime) {
    sign(msg, now_utime);
    lcm.publish(channel, buf_.data(), static_cast<unsigned int>(buf_.size()));
  }
  // Fills the trailer and signs; the encoded bytes are in `bytes()` until the next call.
  template <typename Msg>
  void sign(Msg& msg, core::TimeUs now_utime) {
    msg.sender = sender_;
    msg.sender_seq = ++seq_;
    msg.sent_utime = now_utime;
    encode_signed(msg, key_, buf_);
  }
  const std::vector<std::uint8_t>& bytes() const { return buf_; }
  const std::string& sender() const { return sender_; }
  std::int64_t last_seq() const { return seq_; }

 private:
  std::string sender_;
  core::MacKey key_;
  std::int64_t seq_;
  std::vector<std::uint8_t> buf_;
};

// What a consumer's config says about one input channel.
struct InputAuth {
  std::string sender;                  // the one accepted sender
  std::vector<core::AuthKey> keys;     // one, or two during a key changeover
  core::DurationUs max_age_us = 0;     // age window: older utimes are rejected
  core::DurationUs max_future_us = 0;  // newer than now + this: rejected
  core::DurationUs max_clock_skew_us = 0;   // sender clock ahead by more: "clock skew" fault
  core::DurationUs skew_window_us = 2'000'000;  // the skew estimate's sliding window
};

class SignedInput {
 public:
  // `metric_prefix` e.g. "tracks_" (HEALTH "tracks_rejected_bad_tag"); `health` may be null.
  SignedInput(std::string channel, InputAuth auth, HealthReporter* health, std::string metric_prefix);

  // After `msg` was decoded from `data`: true when accepted. A rejection is
  // counted, logged (rate-limited, "rogue") and leaves everything as it was.
  template <typename Msg>
  bool accept(const void* data, std::size_t size, const Msg& msg, core::TimeUs now_utime, core::TimeUs now_mono) {
    const core::TagCheck tag = check_bytes(data, size, macs_);
    // Every message the real sender signed tells its clock, even one that is
    // then refused (a fast clock's first message lies outside the window until
    // the estimate has it). A replayed one's old sent_utime cannot lower the minimum.
    if (tag == core::TagCheck::kValid && msg.sender == auth_.sender) skew_.add(now_utime, msg.sent_utime, now_mono);
    const core::Envelope e{msg.sender, msg.sender_seq, to_local(msg.utime, now_mono), tag};
    return finish(verifier_.check(e, now_utime, now_mono), msg.sender, now_mono);
  }
  template <typename Msg>
  bool accept(const lcm::ReceiveBuffer* rbuf, const Msg& msg, const Clock& clock) {
    return accept(rbuf->data, rbuf->data_size, msg, clock.now_utime(), clock.now_mono());
  }

  // A utime of this sender on our epoch clock (corrected by the skew estimate).
  core::TimeUs to_local(core::TimeUs sender_utime, core::TimeUs now_mono) const {
    return skew_.to_local(sender_utime, now_mono);
  }
  // How far the sender's clock is ahead of ours, us (nothing before the first message).
  std::optional<core::DurationUs> clock_ahead_us(core::TimeUs now_mono) const { return skew_.ahead_us(now_mono); }

  // "clock skew: sender 'tracker' on TRACKS is 0.300 s ahead of this host (bound 0.050 s)", or nothing.
  std::optional<std::string> skew_fault(core::TimeUs now_mono) const;
  // Rejections within the last hold_us.
  bool rogue(core::TimeUs now_mono, core::DurationUs hold_us) const { return verifier_.rogue(now_mono, hold_us); }
  // "rogue input on TRACKS: 12 rejected (last: bad_tag, claimed sender 'tracker': ...)".
  std::string rogue_reason() const;

  // Gauges for HEALTH: "<prefix>clock_ahead_ms", "<prefix>accepted".
  void report(HealthReporter& health, core::TimeUs now_mono) const;

  const std::string& channel() const { return channel_; }
  const core::ChannelVerifier& verifier() const { return verifier_; }
  const InputAuth& auth() const { return auth_; }

 private:
  bool finish(const core::ChannelVerdict& v, const std::string& claimed_sender, core::TimeUs now_mono);

  std::string channel_;
  InputAuth auth_;
  std::vector<core::MacKey> macs_;  // auth_.keys, prepared once
  HealthReporter* health_;
  std::string prefix_;
  core::ChannelVerifier verifier_;
  core::ClockSkewEstimator skew_;
  core::LogRateLimit log_limit_;  // one "rogue" line a second for this channel
};

}  // namespace ssm::common
