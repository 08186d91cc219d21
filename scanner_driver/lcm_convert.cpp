#include "lcm_convert.hpp"

namespace ssm::scanner_driver {

ssm::laser_scan_t to_lcm(const core::DeviceScan& scan, const std::string& scanner_id, const ScanStamp& stamp) {
  ssm::laser_scan_t m;
  m.utime = stamp.host_us;
  m.device_utime = stamp.device_us;
  m.scanner_id = scanner_id;
  m.seq = static_cast<int32_t>(scan.scan_counter);
  m.angle_min_rad = scan.angle_min_rad;
  m.angle_increment_rad = scan.angle_increment_rad;
  m.range_min_m = scan.range_min_m;
  m.range_max_m = scan.range_max_m;
  m.scan_time_s = scan.scan_time_s;
  m.ranges_m = scan.ranges_m;
  m.nranges = static_cast<int32_t>(m.ranges_m.size());
  m.intensities = scan.intensities;
  m.nintensities = static_cast<int32_t>(m.intensities.size());
  return m;
}

}  // namespace ssm::scanner_driver
