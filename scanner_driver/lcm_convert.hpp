#pragma once
// The one place where core scan types become LCM messages.
#include <string>

#include "ssm/core/devices/device_scan.hpp"
#include "ssm/core/base/time.hpp"
#include "ssm/laser_scan_t.hpp"

namespace ssm::scanner_driver {

struct ScanStamp {
  core::TimeUs host_us = 0;    // measurement time on the host clock
  core::TimeUs device_us = 0;  // the same instant on the device clock (unwrapped)
};

// Range limits are not in the telegram: range_min_m is the SICK near limit
// (0.05 m), range_max_m the largest encodable range (DecodedScan::range_max_m).
ssm::laser_scan_t to_lcm(const core::DeviceScan& scan, const std::string& scanner_id, const ScanStamp& stamp);

}  // namespace ssm::scanner_driver
