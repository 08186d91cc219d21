#pragma once
// Assembles frames across scanners by time. A frame holds at most one scan
// per scanner and is released as soon as every scanner that is not silent has
// delivered one, when a scanner delivers a second scan before the others, or
// when max_wait has passed since its first scan arrived. A scanner is silent
// when nothing arrived from it for silent_timeout. Arrival times (not the
// measurement stamps, which lag by the scanner latency) drive the waiting;
// offline re-tracking passes the log's receive times, so it is deterministic.
//
// Scanners at different rates (a 15 Hz and a 40 Hz one): most frames hold a
// new scan of the fast scanner only. A frame also carries, for each scanner
// without a new scan in it, that scanner's newest scan while it is current:
// it arrived at most kHeldPeriods of that scanner's own period ago (period =
// the last interval between its scans' stamps). Tracks update on the new scans
// only (a measurement is used once); the frame's coverage (status, occlusion)
// counts the current held scans as well, so a slower scanner is not "missing"
// from every frame it cannot be in. A scanner whose newest scan is older is
// missing, and after silent_timeout silent, as before.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ssm/core/cell/scan.hpp"

namespace ssm::core::inline tracking {

struct AssemblerParams {
  double max_wait_s = 0.03;
  double silent_timeout_s = 0.2;
};

struct Frame {
  std::vector<std::optional<Scan>> scans;   // new scans, by scanner index
  // By scanner index: its newest scan, already used by an earlier frame, when
  // it has no new scan here and that scan is current; else null.
  std::vector<std::shared_ptr<const Scan>> held;
  TimeUs stamp_us = 0;                      // newest scan stamp in the frame
  int count() const;
  // Has a new scan from `scanner` or a current held one.
  bool covers(std::size_t scanner) const;
  // The newest scan of `scanner` in this frame (new or held); null when neither.
  const Scan* newest(std::size_t scanner) const;
};

// A held scan is current for this many of its scanner's periods after it arrived.
inline constexpr double kHeldPeriods = 1.5;

enum class AddResult { accepted, duplicate, out_of_order, unknown_scanner };
const char* to_string(AddResult r);

class FrameAssembler {
 public:
  FrameAssembler(std::vector<std::string> scanner_ids, const AssemblerParams& params);

  // Adds a checked scan; frames that become complete are appended to `ready`.
  AddResult add(Scan scan, TimeUs arrival_us, std::vector<Frame>& ready);
  // Releases a waiting frame whose wait has expired.
  void poll(TimeUs now_us, std::vector<Frame>& ready);

  int index_of(const std::string& id) const;
  const std::vector<std::string>& ids() const { return ids_; }
  bool silent(int scanner, TimeUs now_us) const;
  // Seconds since the last scan arrived from that scanner (infinity if never).
  double age_s(int scanner, TimeUs now_us) const;

 private:
  void release(TimeUs now_us, std::vector<Frame>& ready);
  std::vector<std::string> ids_;
  AssemblerParams params_;
  std::vector<std::optional<Scan>> pending_;
  std::vector<std::shared_ptr<const Scan>> newest_;  // the newest scan released, per scanner
  std::vector<TimeUs> newest_arrival_;                // when it arrived
  std::vector<TimeUs> period_us_;                     // last stamp interval (0: not known yet)
  std::vector<TimeUs> last_stamp_, last_arrival_;
  std::vector<bool> seen_;
  TimeUs first_pending_arrival_ = 0;
  TimeUs first_arrival_ = 0;
  bool started_ = false;
};

}  // namespace ssm::core::tracking
