#pragma once
// The tracker's status policy: whether a TRACKS list is OK, DEGRADED or FAULT
// and what its text says, when a FAULT list is due without a frame, and the
// level of the tracker's HEALTH. Pure: what the frame assembler says of each
// scanner and the times are arguments (the arrivals' timeline).
//
// - A frame's list is OK when every scanner contributed, DEGRADED when some
//   did not (the text names each: silent for how long, or missing from this
//   frame; and its last rejected scan's reason while that is at most
//   silent_timeout_s old), and FAULT while an input fault is set (a rogue scan
//   channel, a scanner clock too far ahead: the text starts with it).
// - A FAULT list without a frame is due, at most every fault_period_s, while
//   no scanner delivered a usable scan for more than silent_timeout_s, and
//   while an input fault is set and no list went out for fault_period_s:
//   consumers must see the fault rather than mere silence.
// - HEALTH is FAULT for an input fault or that silence, DEGRADED while a
//   scanner is silent or the last frame was degraded, else OK.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "ssm/core/base/time.hpp"

namespace ssm::core::inline tracking {

enum class TrackListStatus : std::int8_t { kOk = 0, kDegraded = 1, kFault = 2 };  // = track_list_t.STATUS_*

struct StatusVerdict {
  TrackListStatus status = TrackListStatus::kOk;
  std::string text;
};

// One scanner as the frame assembler sees it (FrameAssembler::silent, age_s).
struct ScannerLiveness {
  bool in_frame = false;  // the frame being published covers it: a new scan or a current held one (frame() only)
  bool silent = false;
  double age_s = std::numeric_limits<double>::infinity();  // since its last usable scan
};

struct TrackerStatusParams {
  double silent_timeout_s = 0.2;  // = the assembler's: no usable scan for longer is silence
  double fault_period_s = 0.04;   // FAULT lists without frames at most this often
};

class TrackerStatusPolicy {
 public:
  TrackerStatusPolicy(std::vector<std::string> scanner_ids, TrackerStatusParams params);

  // What happened, at times > 0 (0 stands for "never").
  void saw(TimeUs now_us);  // a scan or a poll: the first one starts the silence clock
  // A scan of scanner `scanner` (cell order): usable, or rejected for `rejected`.
  void scan(std::size_t scanner, TimeUs arrival_us, std::string rejected = {});
  void set_input_fault(std::optional<std::string> text) { input_fault_ = std::move(text); }
  const std::optional<std::string>& input_fault() const { return input_fault_; }

  // The status of a frame's list published at now_us (one view per scanner).
  StatusVerdict frame(std::span<const ScannerLiveness> scanners, TimeUs now_us);
  // A FAULT list without a frame when one is due at now_us (then counted as published).
  std::optional<StatusVerdict> fault_list(std::span<const ScannerLiveness> scanners, TimeUs now_us);
  // HEALTH at now_us: the status and "FAULT: ...", "DEGRADED: ..." or "ok".
  StatusVerdict health(std::span<const ScannerLiveness> scanners, TimeUs now_us) const;
  bool degraded() const { return degraded_; }  // the last frame's list was

 private:
  // "right silent (no usable scan for 0.42 s)" / "right missing from this frame", and the last rejection.
  std::string scanner_text(std::size_t k, const ScannerLiveness& v, TimeUs now_us) const;
  TimeUs silence_since() const { return std::max(last_usable_us_, first_us_); }

  std::vector<std::string> ids_;
  TrackerStatusParams params_;
  std::vector<std::string> last_reject_;  // per scanner, empty when its last scan was fine
  std::vector<TimeUs> last_reject_us_;
  TimeUs first_us_ = 0;
  TimeUs last_usable_us_ = 0;
  TimeUs last_fault_us_ = 0;
  TimeUs last_list_us_ = 0;
  std::optional<std::string> input_fault_;
  bool degraded_ = false;
  std::string degraded_text_;
};

}  // namespace ssm::core::tracking
