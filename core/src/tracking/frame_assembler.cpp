#include "ssm/core/tracking/frame_assembler.hpp"

#include <cmath>

namespace ssm::core::inline tracking {

int Frame::count() const {
  int n = 0;
  for (const auto& s : scans) n += s.has_value() ? 1 : 0;
  return n;
}

bool Frame::covers(std::size_t i) const { return newest(i) != nullptr; }

const Scan* Frame::newest(std::size_t i) const {
  if (i < scans.size() && scans[i]) return &*scans[i];
  if (i < held.size() && held[i]) return held[i].get();
  return nullptr;
}

const char* to_string(AddResult r) {
  switch (r) {
    case AddResult::accepted: return "accepted";
    case AddResult::duplicate: return "duplicate timestamp";
    case AddResult::out_of_order: return "out-of-order timestamp";
    case AddResult::unknown_scanner: return "unknown scanner";
  }
  return "?";
}

FrameAssembler::FrameAssembler(std::vector<std::string> ids, const AssemblerParams& params)
    : ids_(std::move(ids)), params_(params) {
  pending_.resize(ids_.size());
  newest_.resize(ids_.size());
  newest_arrival_.assign(ids_.size(), 0);
  period_us_.assign(ids_.size(), 0);
  last_stamp_.assign(ids_.size(), 0);
  last_arrival_.assign(ids_.size(), 0);
  seen_.assign(ids_.size(), false);
}

int FrameAssembler::index_of(const std::string& id) const {
  for (std::size_t i = 0; i < ids_.size(); ++i)
    if (ids_[i] == id) return static_cast<int>(i);
  return -1;
}

bool FrameAssembler::silent(int i, TimeUs now_us) const {
  // A scanner never heard from is silent once the timeout has passed since the first scan.
  const TimeUs since = seen_[i] ? last_arrival_[i] : first_arrival_;
  return started_ && us_to_s(now_us - since) > params_.silent_timeout_s;
}

double FrameAssembler::age_s(int i, TimeUs now_us) const {
  return seen_[i] ? us_to_s(now_us - last_arrival_[i]) : INFINITY;
}

void FrameAssembler::release(TimeUs now_us, std::vector<Frame>& ready) {
  Frame f;
  f.scans.resize(ids_.size());
  f.held.resize(ids_.size());
  bool any = false;
  for (std::size_t i = 0; i < ids_.size(); ++i) {
    if (!pending_[i]) continue;
    any = true;
    f.stamp_us = std::max(f.stamp_us, pending_[i]->stamp_us);
    newest_[i] = std::make_shared<const Scan>(*pending_[i]);
    newest_arrival_[i] = last_arrival_[i];
    f.scans[i] = std::move(pending_[i]);
    pending_[i].reset();
  }
  if (!any) return;
  for (std::size_t i = 0; i < ids_.size(); ++i) {
    if (f.scans[i] || !newest_[i] || period_us_[i] <= 0) continue;
    if (static_cast<double>(now_us - newest_arrival_[i]) <= kHeldPeriods * static_cast<double>(period_us_[i]))
      f.held[i] = newest_[i];
  }
  ready.push_back(std::move(f));
}

AddResult FrameAssembler::add(Scan scan, TimeUs arrival_us, std::vector<Frame>& ready) {
  const int i = index_of(scan.scanner_id);
  if (i < 0) return AddResult::unknown_scanner;
  if (seen_[i] && scan.stamp_us == last_stamp_[i]) return AddResult::duplicate;
  if (seen_[i] && scan.stamp_us < last_stamp_[i]) return AddResult::out_of_order;
  if (!started_) first_arrival_ = arrival_us;
  started_ = true;
  // The scanner's period: the last interval between its scans, if it is not a gap.
  if (seen_[i] && us_to_s(scan.stamp_us - last_stamp_[i]) <= params_.silent_timeout_s)
    period_us_[i] = scan.stamp_us - last_stamp_[i];
  seen_[i] = true;
  last_stamp_[i] = scan.stamp_us;
  last_arrival_[i] = arrival_us;
  // A second scan before the others completed the frame: release it first.
  if (pending_[i]) release(arrival_us, ready);
  bool empty = true;
  for (const auto& p : pending_) empty = empty && !p;
  if (empty) first_pending_arrival_ = arrival_us;
  pending_[i] = std::move(scan);
  bool complete = true;
  for (std::size_t j = 0; j < ids_.size(); ++j)
    if (!pending_[j] && !silent(static_cast<int>(j), arrival_us)) complete = false;
  if (complete) release(arrival_us, ready);
  return AddResult::accepted;
}

void FrameAssembler::poll(TimeUs now_us, std::vector<Frame>& ready) {
  bool any = false;
  for (const auto& p : pending_) any = any || p.has_value();
  if (!any) return;
  if (us_to_s(now_us - first_pending_arrival_) >= params_.max_wait_s) release(now_us, ready);
}

}  // namespace ssm::core::tracking
