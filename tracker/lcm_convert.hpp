#pragma once
// The one place the tracker converts between LCM messages and core types.
#include <string>
#include <vector>

#include "ssm/core/cell_config.hpp"
#include "ssm/core/scan.hpp"
#include "ssm/core/track_manager.hpp"
#include "ssm/laser_scan_t.hpp"
#include "ssm/occlusion_map_t.hpp"
#include "ssm/track_list_t.hpp"

namespace ssm::tracker {

// Copies the scan; the checks (beam count, angles, ranges) are core::check_scan's.
// An nranges that disagrees with the array is the LCM encoder's business and
// cannot happen after decoding, but the copy never reads past the array.
core::Scan to_scan(const ssm::laser_scan_t& m);

// to_scan's inverse: `scan` as scanner `s` sends it (utime = device_utime = the
// scan's stamp, no intensities), for tests, benchmarks and generated logs.
ssm::laser_scan_t to_scan_msg(const core::Scan& scan, const core::ScannerConfig& s, int32_t seq = 0);

ssm::track_t to_track_msg(const core::Track& t, core::TimeUs stamp_us);

void add_polygons(ssm::occlusion_map_t& m, const std::vector<core::Polygon>& polys, int8_t kind);

}  // namespace ssm::tracker
