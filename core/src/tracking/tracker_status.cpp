#include "ssm/core/tracking/tracker_status.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ssm::core::inline tracking {

namespace {

std::string seconds(double s) {
  if (!std::isfinite(s)) return "ever";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f s", s);
  return buf;
}

void append(std::string& list, const std::string& item) { list += (list.empty() ? "" : "; ") + item; }

}  // namespace

TrackerStatusPolicy::TrackerStatusPolicy(std::vector<std::string> scanner_ids, TrackerStatusParams params)
    : ids_(std::move(scanner_ids)),
      params_(params),
      last_reject_(ids_.size()),
      last_reject_us_(ids_.size(), 0) {}

void TrackerStatusPolicy::saw(TimeUs now_us) {
  if (first_us_ == 0) first_us_ = now_us;
}

void TrackerStatusPolicy::scan(std::size_t scanner, TimeUs arrival_us, std::string rejected) {
  if (rejected.empty()) last_usable_us_ = arrival_us;
  else last_reject_us_.at(scanner) = arrival_us;
  last_reject_.at(scanner) = std::move(rejected);
}

std::string TrackerStatusPolicy::scanner_text(std::size_t k, const ScannerLiveness& v, TimeUs now_us) const {
  std::string t = v.silent || !std::isfinite(v.age_s) ? ids_[k] + " silent (no usable scan for " + seconds(v.age_s) + ")"
                                                      : ids_[k] + " missing from this frame";
  if (!last_reject_[k].empty() && us_to_s(now_us - last_reject_us_[k]) <= params_.silent_timeout_s)
    t += ", last scan rejected: " + last_reject_[k];
  return t;
}

StatusVerdict TrackerStatusPolicy::frame(std::span<const ScannerLiveness> scanners, TimeUs now_us) {
  std::string missing;
  for (std::size_t k = 0; k < scanners.size(); ++k)
    if (!scanners[k].in_frame) append(missing, scanner_text(k, scanners[k], now_us));
  degraded_ = !missing.empty();
  degraded_text_ = missing;
  last_list_us_ = now_us;
  StatusVerdict v{TrackListStatus::kOk, "ok"};
  if (degraded_) v = {TrackListStatus::kDegraded, "degraded: " + missing};
  // The tracks go on (they are right once the input is trusted again), but no
  // consumer may decide on them: a person may be hidden behind the forgery.
  if (input_fault_) v = {TrackListStatus::kFault, *input_fault_ + (degraded_ ? "; " + v.text : "")};
  return v;
}

std::optional<StatusVerdict> TrackerStatusPolicy::fault_list(std::span<const ScannerLiveness> scanners, TimeUs now_us) {
  const TimeUs since = silence_since();
  const bool silent = us_to_s(now_us - since) > params_.silent_timeout_s;
  // An input fault with frames flowing is in their status; without frames it
  // still has to reach the consumers at the fault period.
  const bool input_fault_due =
      input_fault_ && (last_list_us_ == 0 || us_to_s(now_us - last_list_us_) >= params_.fault_period_s);
  if (!silent && !input_fault_due) return std::nullopt;
  if (last_fault_us_ != 0 && us_to_s(now_us - last_fault_us_) < params_.fault_period_s) return std::nullopt;
  last_fault_us_ = last_list_us_ = now_us;
  std::string text = input_fault_.value_or("");
  if (silent) {
    append(text, "no usable scan for " + seconds(us_to_s(now_us - since)));
    for (std::size_t k = 0; k < scanners.size(); ++k) text += "; " + scanner_text(k, scanners[k], now_us);
  }
  return StatusVerdict{TrackListStatus::kFault, std::move(text)};
}

StatusVerdict TrackerStatusPolicy::health(std::span<const ScannerLiveness> scanners, TimeUs now_us) const {
  if (input_fault_) return {TrackListStatus::kFault, "FAULT: " + *input_fault_};
  const TimeUs since = silence_since();
  if (first_us_ != 0 && us_to_s(now_us - since) > params_.silent_timeout_s)
    return {TrackListStatus::kFault, "FAULT: no usable scan for " + seconds(us_to_s(now_us - since))};
  std::string silent;
  for (std::size_t k = 0; k < scanners.size(); ++k)
    if (scanners[k].silent) append(silent, scanner_text(k, scanners[k], now_us));
  if (!silent.empty()) return {TrackListStatus::kDegraded, "DEGRADED: " + silent};
  if (degraded_) return {TrackListStatus::kDegraded, "DEGRADED: " + degraded_text_};
  return {TrackListStatus::kOk, "ok"};
}

}  // namespace ssm::core::tracking
