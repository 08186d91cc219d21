#include "lcm_convert.hpp"

#include <algorithm>

#include "ssm/health_t.hpp"

namespace ssm::tracker {

core::Scan to_scan(const ssm::laser_scan_t& m) {
  core::Scan s;
  s.scanner_id = m.scanner_id;
  s.stamp_us = m.utime;
  s.angle_min_rad = m.angle_min_rad;
  s.angle_increment_rad = m.angle_increment_rad;
  const std::size_t n = std::min<std::size_t>(std::max(m.nranges, 0), m.ranges_m.size());
  s.ranges_m.assign(m.ranges_m.begin(), m.ranges_m.begin() + static_cast<std::ptrdiff_t>(n));
  return s;
}

ssm::laser_scan_t to_scan_msg(const core::Scan& scan, const core::ScannerConfig& s, int32_t seq) {
  ssm::laser_scan_t m{};
  m.utime = scan.stamp_us;
  m.device_utime = scan.stamp_us;
  m.scanner_id = s.id;
  m.seq = seq;
  m.angle_min_rad = scan.angle_min_rad;
  m.angle_increment_rad = scan.angle_increment_rad;
  m.range_min_m = s.range_min_m;
  m.range_max_m = s.range_max_m;
  m.scan_time_s = 1.0 / s.rate_hz;
  m.nranges = static_cast<int32_t>(scan.ranges_m.size());
  m.ranges_m = scan.ranges_m;
  m.nintensities = 0;
  return m;
}

ssm::track_t to_track_msg(const core::Track& t, core::TimeUs stamp_us) {
  ssm::track_t m{};
  m.id = t.id;
  m.state = static_cast<int8_t>(t.state);
  const auto& x = t.kf.x();
  m.x_m = x(0);
  m.y_m = x(1);
  m.vx_m_s = x(2);
  m.vy_m_s = x(3);
  m.radius_m = t.radius_m;
  const auto& P = t.kf.P();
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) m.covariance[i][j] = P(i, j);
  m.leg_count = static_cast<int8_t>(t.leg_count);
  m.age_s = core::us_to_s(stamp_us - t.born_us);
  m.time_since_update_s = core::us_to_s(stamp_us - t.updated_us);
  return m;
}

void add_polygons(ssm::occlusion_map_t& m, const std::vector<core::Polygon>& polys, int8_t kind) {
  for (const auto& poly : polys) {
    ssm::polygon_t p;
    p.kind = kind;
    p.npoints = static_cast<int32_t>(poly.size());
    for (const auto& v : poly) {
      p.x_m.push_back(v.x_m);
      p.y_m.push_back(v.y_m);
    }
    m.polygons.push_back(std::move(p));
  }
  m.npolygons = static_cast<int32_t>(m.polygons.size());
}

ssm::track_list_t to_track_list(const TrackListHeader& h, const core::Frame* frame,
                                const std::vector<core::Track>& tracks) {
  ssm::track_list_t m{};
  m.utime = h.utime;
  m.tracker_name = h.tracker_name;
  m.seq = h.seq;
  m.status = to_lcm(h.status.status);
  m.status_text = h.status.text;
  if (frame)
    for (const auto& scan : frame->scans)
      if (scan) {
        m.scan_ids.push_back(scan->scanner_id);
        m.scan_utimes.push_back(scan->sender_stamp_us.value_or(scan->stamp_us));
      }
  m.nscans = static_cast<int32_t>(m.scan_ids.size());
  for (const auto& t : tracks) m.tracks.push_back(to_track_msg(t, h.utime));
  m.ntracks = static_cast<int32_t>(m.tracks.size());
  return m;
}

int8_t to_lcm(core::TrackListStatus s) {
  switch (s) {
    case core::TrackListStatus::kOk: return ssm::track_list_t::STATUS_OK;
    case core::TrackListStatus::kDegraded: return ssm::track_list_t::STATUS_DEGRADED;
    case core::TrackListStatus::kFault: break;
  }
  return ssm::track_list_t::STATUS_FAULT;
}

int8_t to_health_level(core::TrackListStatus s) {
  switch (s) {
    case core::TrackListStatus::kOk: return ssm::health_t::LEVEL_OK;
    case core::TrackListStatus::kDegraded: return ssm::health_t::LEVEL_WARN;
    case core::TrackListStatus::kFault: break;
  }
  return ssm::health_t::LEVEL_ERROR;
}

ssm::occlusion_map_t to_occlusion_map(core::TimeUs utime, const std::string& tracker_name,
                                      const std::vector<core::Polygon>& static_polys,
                                      const std::vector<core::Polygon>& dynamic_polys) {
  ssm::occlusion_map_t o{};
  o.utime = utime;
  o.tracker_name = tracker_name;
  add_polygons(o, static_polys, ssm::polygon_t::KIND_STATIC);
  add_polygons(o, dynamic_polys, ssm::polygon_t::KIND_DYNAMIC);
  return o;
}

}  // namespace ssm::tracker
