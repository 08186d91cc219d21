#pragma once
// The one place the tracker converts between LCM messages and core types.
#include <string>
#include <vector>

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

ssm::track_t to_track_msg(const core::Track& t, core::TimeUs stamp_us);

void add_polygons(ssm::occlusion_map_t& m, const std::vector<core::Polygon>& polys, int8_t kind);

}  // namespace ssm::tracker
