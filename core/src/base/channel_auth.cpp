#include "ssm/core/base/channel_auth.hpp"

#include <cstdio>
#include <numeric>

namespace ssm::core::inline base {

const char* to_string(Rejection r) {
  switch (r) {
    case Rejection::kUnsigned: return "unsigned";
    case Rejection::kBadTag: return "bad_tag";
    case Rejection::kUnknownSender: return "unknown_sender";
    case Rejection::kReplayed: return "replayed";
    case Rejection::kOutOfWindow: return "out_of_window";
  }
  return "?";
}

std::int64_t ChannelVerifier::rejected_total() const {
  return std::accumulate(rejected_.begin(), rejected_.end(), std::int64_t{0});
}

ChannelVerdict ChannelVerifier::reject(Rejection r, std::string detail, std::string_view sender, TimeUs now_mono) {
  ++rejected_[static_cast<int>(r)];
  last_rejected_mono_ = now_mono;
  last_rejected_sender_ = std::string(sender);
  last_rejection_ = ChannelVerdict{false, r, std::move(detail)};
  return last_rejection_;
}

ChannelVerdict ChannelVerifier::check(const Envelope& e, TimeUs now_utime, TimeUs now_mono) {
  char buf[160];
  switch (e.tag) {
    case TagCheck::kUnsigned: return reject(Rejection::kUnsigned, "no authentication tag", e.sender, now_mono);
    case TagCheck::kInvalid:
      return reject(Rejection::kBadTag, "tag matches no accepted key", e.sender, now_mono);
    case TagCheck::kValid: break;
  }
  if (e.sender != policy_.sender)
    return reject(Rejection::kUnknownSender,
                  "validly signed by '" + std::string(e.sender) + "', but only '" + policy_.sender +
                      "' may publish here (a second sender on one channel)",
                  e.sender, now_mono);
  const DurationUs age_us = now_utime - e.utime;
  if (age_us > policy_.max_age_us || -age_us > policy_.max_future_us) {
    std::snprintf(buf, sizeof buf, "utime %+.3f s from now, outside the window [-%.3f, +%.3f] s",
                  us_to_s(-age_us), us_to_s(policy_.max_age_us), us_to_s(policy_.max_future_us));
    return reject(Rejection::kOutOfWindow, buf, e.sender, now_mono);
  }
  if (last_seq_ && e.sender_seq <= *last_seq_) {
    std::snprintf(buf, sizeof buf, "sender_seq %lld not above %lld (a replay, or two processes named '%.40s')",
                  static_cast<long long>(e.sender_seq), static_cast<long long>(*last_seq_),
                  std::string(e.sender).c_str());
    return reject(Rejection::kReplayed, buf, e.sender, now_mono);
  }
  last_seq_ = e.sender_seq;
  ++accepted_;
  return ChannelVerdict{true, Rejection::kUnsigned, {}};
}

}  // namespace ssm::core::base
