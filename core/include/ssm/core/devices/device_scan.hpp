#pragma once
// One whole scan as a scanner sent it, in the scanner's own counter-clockwise
// frame, whatever the protocol (CoLa-A, CoLa-B, SCIP 2.0): what a ScannerLink
// hands out and the scanner session stamps.
#include <cstdint>
#include <vector>

namespace ssm::core::inline devices {

struct DeviceScan {
  std::uint32_t scan_counter = 0;
  std::uint32_t telegram_counter = 0;
  // Device clock, microseconds, raw: within [0, ScannerLink::device_clock_range_us())
  // (the session unwraps it). Measurement time of the scan and the time it left.
  std::int64_t device_scan_us = 0;
  std::int64_t device_transmission_us = 0;
  double angle_min_rad = 0.0;               // frame angle of beam 0
  double angle_increment_rad = 0.0;
  double scan_time_s = 0.0;                 // 1 / scan frequency (0 when the device does not say)
  double range_min_m = 0.05;                // nearest valid echo
  double range_max_m = 0.0;                 // largest valid or encodable range
  std::vector<float> ranges_m;              // 0 = no echo
  std::vector<float> intensities;           // empty when the device sends none
  std::uint32_t extra_echoes = 0;           // multi-echo devices: echoes after the first, counted and not used
};

}  // namespace ssm::core::devices
