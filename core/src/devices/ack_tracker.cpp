#include "ssm/core/devices/ack_tracker.hpp"

namespace ssm::core::inline devices {

void AckTracker::sent(std::int64_t seq, robot_line::BridgeOp op, TimeUs now_us) {
  pending_[seq] = {op, now_us};
  // A peer that never acknowledges must not grow memory.
  while (pending_.size() > kMaxRemembered) pending_.erase(pending_.begin());
}

AckTracker::Outcome AckTracker::acked(std::int64_t seq, TimeUs now_us) {
  if (auto it = pending_.find(seq); it != pending_.end()) {
    const Outcome o{now_us - it->second.sent_us > timeout_us_ ? Result::kLate : Result::kOnTime, it->second.op,
                    now_us - it->second.sent_us};
    pending_.erase(it);
    return o;
  }
  if (auto it = overdue_.find(seq); it != overdue_.end()) {
    const Outcome o{Result::kLate, it->second.op, now_us - it->second.sent_us};
    overdue_.erase(it);
    return o;
  }
  return {};
}

std::vector<AckTracker::Overdue> AckTracker::expire(TimeUs now_us) {
  std::vector<Overdue> out;
  for (auto it = pending_.begin(); it != pending_.end();) {
    if (now_us - it->second.sent_us > timeout_us_) {
      out.push_back({it->first, it->second.op});
      overdue_.insert(*it);
      it = pending_.erase(it);
    } else {
      ++it;
    }
  }
  while (overdue_.size() > kMaxRemembered) overdue_.erase(overdue_.begin());
  return out;
}

std::optional<TimeUs> AckTracker::next_deadline_us() const {
  std::optional<TimeUs> next;
  for (const auto& [seq, p] : pending_)
    if (!next || p.sent_us + timeout_us_ + 1 < *next) next = p.sent_us + timeout_us_ + 1;
  return next;
}

void AckTracker::reset() {
  pending_.clear();
  overdue_.clear();
}

}  // namespace ssm::core::devices
