#pragma once
// The one place the tracker converts between LCM messages and core types.
#include <string>
#include <vector>

#include "ssm/core/cell/cell_config.hpp"
#include "ssm/core/tracking/frame_assembler.hpp"
#include "ssm/core/cell/scan.hpp"
#include "ssm/core/tracking/track_manager.hpp"
#include "ssm/core/tracking/tracker_status.hpp"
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

// What a TRACKS message says besides its tracks.
struct TrackListHeader {
  core::TimeUs utime = 0;     // the frame's stamp, or now for a FAULT list without a frame
  std::string tracker_name;
  int32_t seq = 0;
  core::StatusVerdict status;  // status and status_text
};

// The one place a track_list_t is built (the trailer is the signer's): the
// frame's scans (none when `frame` is null) and `tracks` aged at h.utime.
ssm::track_list_t to_track_list(const TrackListHeader& h, const core::Frame* frame,
                                const std::vector<core::Track>& tracks);

// track_list_t.STATUS_* and the HEALTH level of a status (OK, WARN, ERROR).
int8_t to_lcm(core::TrackListStatus s);
int8_t to_health_level(core::TrackListStatus s);

// The one place an occlusion_map_t is built.
ssm::occlusion_map_t to_occlusion_map(core::TimeUs utime, const std::string& tracker_name,
                                      const std::vector<core::Polygon>& static_polys,
                                      const std::vector<core::Polygon>& dynamic_polys);

}  // namespace ssm::tracker
