#pragma once
// One scan of one 2-D laser scanner as the core sees it (the LCM type is
// converted at the process boundary), and its validation against the
// scanner geometry of the cell configuration.
#include <optional>
#include <string>
#include <vector>

#include "ssm/core/cell/cell_config.hpp"
#include "ssm/core/base/time.hpp"

namespace ssm::core::inline cell {

struct Scan {
  std::string scanner_id;
  TimeUs stamp_us = 0;            // measurement time, on the consumer's clock
  double angle_min_rad = 0.0;     // bearing of beam 0 in the scanner frame
  double angle_increment_rad = 0.0;
  std::vector<float> ranges_m;    // 0 = no echo
  // stamp_us as the sender stamped it, on its clock, when the consumer
  // corrected it for clock skew (docs/time.md): the scan's identity in a log.
  std::optional<TimeUs> sender_stamp_us{};
};

// Why a scan was rejected; empty when it is usable. Checks: beam count and
// angles against `scanner`, every range finite, >= 0 and not absurd
// (> absurd_factor * range_max_m). Ranges in (0, range_min) or in
// (range_max, absurd] are usable and later read as "no echo".
struct ScanCheck {
  bool ok = true;
  std::string reason;   // e.g. "3 NaN/inf ranges (first at beam 17)"
};
ScanCheck check_scan(const Scan& scan, const ScannerConfig& scanner, double absurd_factor = 1.5);

// A usable echo: range_min <= r <= range_max.
inline bool is_echo(float r, const ScannerConfig& s) {
  return r >= s.range_min_m && r <= s.range_max_m;
}

}  // namespace ssm::core::cell
