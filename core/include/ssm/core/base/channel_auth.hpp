#pragma once
// Which messages a consumer accepts on one safety input channel
// (docs/authentication.md). One known sender per channel, a valid tag, a
// sequence number above the last accepted one, a utime inside the input's age
// window. Everything else is rejected, counted by reason, and makes the
// channel "rogue" for the hold time after the last rejection: a consumer that
// makes safety decisions stops while a channel is rogue, since a person may
// be hidden behind the forgery. Rejected messages never replace accepted ones.
//
// Pure: the caller computes the TagCheck over the received bytes
// (message_auth.hpp) and passes the clocks in: `now_utime` (epoch, compared
// with utime) and `now_mono` (monotonic, for the hold).
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "ssm/core/base/message_auth.hpp"
#include "ssm/core/base/time.hpp"

namespace ssm::core::inline base {

// What the consumer reads from a received message's trailer.
struct Envelope {
  std::string_view sender;
  std::int64_t sender_seq = 0;
  TimeUs utime = 0;  // the message's measurement time, sender's clock (after skew correction)
  TagCheck tag = TagCheck::kUnsigned;
};

enum class Rejection : std::int8_t {
  kUnsigned,       // no tag
  kBadTag,         // a tag that matches no accepted key
  kUnknownSender,  // valid tag, but not the sender this channel accepts (a second tracker)
  kReplayed,       // sender_seq not above the last accepted one (a replay, or two processes with one name)
  kOutOfWindow,    // utime outside the age window (an old log replayed, a clock far off)
};
inline constexpr int kRejectionCount = 5;
// Metric-style name: "unsigned", "bad_tag", "unknown_sender", "replayed", "out_of_window".
const char* to_string(Rejection r);

struct ChannelPolicy {
  std::string channel;           // for messages, e.g. "TRACKS"
  std::string sender;            // the one accepted sender
  DurationUs max_age_us = 0;     // utime older than now - max_age: rejected
  DurationUs max_future_us = 0;  // utime newer than now + max_future: rejected
};

struct ChannelVerdict {
  bool accepted = false;
  Rejection rejection = Rejection::kUnsigned;  // when !accepted
  std::string detail;                          // when !accepted: what was wrong, for the log
};

class ChannelVerifier {
 public:
  explicit ChannelVerifier(ChannelPolicy policy) : policy_(std::move(policy)) {}

  // Checks in this order: tag present, tag valid, sender, age window, sequence.
  // Accepting records sender_seq; rejecting records now_mono.
  ChannelVerdict check(const Envelope& e, TimeUs now_utime, TimeUs now_mono);

  // True while messages are being rejected: from a rejection until `hold_us`
  // of monotonic time has passed without another.
  bool rogue(TimeUs now_mono, DurationUs hold_us) const {
    return last_rejected_mono_ && now_mono - *last_rejected_mono_ < hold_us;
  }
  std::optional<TimeUs> last_rejected_mono() const { return last_rejected_mono_; }
  // The sender named by the last rejected message (may be forged).
  const std::string& last_rejected_sender() const { return last_rejected_sender_; }
  const ChannelVerdict& last_rejection() const { return last_rejection_; }

  std::int64_t accepted() const { return accepted_; }
  std::int64_t rejected(Rejection r) const { return rejected_[static_cast<int>(r)]; }
  std::int64_t rejected_total() const;
  const ChannelPolicy& policy() const { return policy_; }
  std::optional<std::int64_t> last_seq() const { return last_seq_; }

 private:
  ChannelVerdict reject(Rejection r, std::string detail, std::string_view sender, TimeUs now_mono);

  ChannelPolicy policy_;
  std::optional<std::int64_t> last_seq_;
  std::optional<TimeUs> last_rejected_mono_;
  std::string last_rejected_sender_;
  ChannelVerdict last_rejection_;
  std::int64_t accepted_ = 0;
  std::array<std::int64_t, kRejectionCount> rejected_{};
};

}  // namespace ssm::core::base
