#include "scene_builder.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ssm/common/lcm_decode.hpp"
#include "ssm/core/safety/monitor_config.hpp"

namespace ssm::tools {

Scene scene_from_cell(const core::CellConfig& cell) {
  Scene s;
  s.static_circles = cell.circles;
  s.static_segments = cell.segments;
  s.protected_area = cell.protected_area;
  for (const auto& sc : cell.scanners) s.scanner_poses.push_back(sc.pose);
  return s;
}

double two_sigma_radius_m(double cxx, double cxy, double cyy) {
  const double m = 0.5 * (cxx + cyy), d = std::sqrt(0.25 * (cxx - cyy) * (cxx - cyy) + cxy * cxy);
  const double l = m + d;
  return std::isfinite(l) && l > 0 ? 2.0 * std::sqrt(l) : 0.0;
}

SceneBuilder::SceneBuilder(core::CellConfig cell, double stale_s)
    : cell_(std::move(cell)), stale_us_(core::s_to_us(stale_s)) {}

void SceneBuilder::on_scan(const ssm::laser_scan_t& m) {
  int index = -1;
  for (std::size_t i = 0; i < cell_.scanners.size(); ++i)
    if (cell_.scanners[i].id == m.scanner_id) index = static_cast<int>(i);
  if (index < 0) {
    ++unknown_scanners_;  // no pose: cannot place the points
    return;
  }
  const core::Pose2& pose = cell_.scanners[static_cast<std::size_t>(index)].pose;
  ScanPoints sp{m.scanner_id, index, {}};
  const auto n = std::min<std::size_t>(m.ranges_m.size(), static_cast<std::size_t>(std::max(0, m.nranges)));
  sp.points.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double r = m.ranges_m[i];
    if (!(r > 0.0) || !std::isfinite(r) || r < m.range_min_m || r > m.range_max_m) continue;
    sp.points.push_back(core::polar_to_point(pose, m.angle_min_rad + static_cast<double>(i) * m.angle_increment_rad, r));
  }
  scans_[m.scanner_id] = {m.utime, std::move(sp)};
}

template <class Msg>
static bool decode_into(const void* data, int size, Msg& m) {
  return size >= 0 && common::decode_lcm(m, data, static_cast<std::size_t>(size));
}

bool SceneBuilder::on_message(const std::string& ch, const void* data, int size) {
  if (ch.rfind(channels.scan_prefix, 0) == 0) {
    ssm::laser_scan_t m;
    if (!decode_into(data, size, m)) return false;
    on_scan(m);
  } else if (ch == channels.tracks) {
    ssm::track_list_t m;
    if (!decode_into(data, size, m)) return false;
    on_tracks(m);
  } else if (ch == channels.occlusion) {
    ssm::occlusion_map_t m;
    if (!decode_into(data, size, m)) return false;
    on_occlusion(m);
  } else if (ch == channels.circles) {
    ssm::robot_circles_t m;
    if (!decode_into(data, size, m)) return false;
    on_circles(m);
  } else if (ch == channels.status) {
    ssm::ssm_status_t m;
    if (!decode_into(data, size, m)) return false;
    on_status(m);
  } else if (ch == channels.truth) {
    ssm::ground_truth_t m;
    if (!decode_into(data, size, m)) return false;
    on_truth(m);
  }
  return true;
}

bool SceneBuilder::fresh(core::TimeUs t, core::TimeUs now) const { return t >= now - stale_us_; }

Scene SceneBuilder::scene(core::TimeUs now, core::TimeUs start) const {
  Scene s = scene_from_cell(cell_);
  s.utime = now;
  s.t_s = core::us_to_s(now - start);
  for (const auto& [id, v] : scans_)
    if (fresh(v.first, now)) s.scans.push_back(v.second);

  if (tracks_ && fresh(tracks_->utime, now)) {
    for (const auto& t : tracks_->tracks) {
      HumanView h;
      h.id = t.id;
      h.centre = {t.x_m, t.y_m};
      h.velocity = {t.vx_m_s, t.vy_m_s};
      h.radius_m = t.radius_m;
      h.uncertainty_radius_m =
          t.radius_m + two_sigma_radius_m(t.covariance[0][0], t.covariance[0][1], t.covariance[1][1]);
      h.coasting = t.state == ssm::track_t::STATE_COASTING;
      if (status_ && fresh(status_->utime, now)) {
        double best = std::numeric_limits<double>::infinity();
        for (const auto& p : status_->pairs)
          if (p.object_id == t.id && p.distance_m - p.separation_m < best)
            best = p.distance_m - p.separation_m, h.separation_m = p.separation_m;
      }
      s.humans.push_back(h);
    }
    static const char* names[] = {"ok", "degraded", "FAULT"};
    s.tracker_status = tracks_->tracker_name + " " +
                       (tracks_->status >= 0 && tracks_->status <= 2 ? names[tracks_->status] : "?");
  }
  if (occlusion_ && fresh(occlusion_->utime, now)) {
    for (const auto& p : occlusion_->polygons) {
      OcclusionView o;
      o.dynamic = p.kind == ssm::polygon_t::KIND_DYNAMIC;
      const auto n = std::min(p.x_m.size(), p.y_m.size());
      for (std::size_t i = 0; i < n; ++i) o.polygon.push_back({p.x_m[i], p.y_m[i]});
      s.occlusions.push_back(std::move(o));
    }
  }
  const bool status_ok = status_ && fresh(status_->utime, now);
  if (circles_ && fresh(circles_->utime, now)) {
    for (const auto& c : circles_->circles) {
      RobotCircleView r{c.name, {c.x_m, c.y_m}, c.radius_m, std::nullopt};
      if (status_ok) {
        double best = std::numeric_limits<double>::infinity();
        for (const auto& p : status_->pairs)
          if (p.robot_circle == c.name && p.distance_m - p.separation_m < best)
            best = p.distance_m - p.separation_m, r.separation_m = p.separation_m;
      }
      s.robot.push_back(r);
    }
  }
  if (status_ok) {
    const auto& st = *status_;
    s.lamp = st.state == ssm::ssm_status_t::STATE_RUN    ? Lamp::run
             : st.state == ssm::ssm_status_t::STATE_SLOW ? Lamp::slow
                                                          : Lamp::stop;  // unknown state: shown as stop
    s.mode = std::string(core::kSeparationModeNames.name(static_cast<core::SeparationMode>(st.mode)));  // "?" if unknown
    s.reason = st.reason;
    if (st.state == ssm::ssm_status_t::STATE_SLOW) s.speed_limit_m_s = st.speed_limit_m_s;
    if (std::isfinite(st.min_margin_m) && !st.pairs.empty()) s.min_margin_m = st.min_margin_m;
    if (st.decisive_pair >= 0 && st.decisive_pair < static_cast<int>(st.pairs.size())) {
      const auto& p = st.pairs[static_cast<std::size_t>(st.decisive_pair)];
      s.decisive_distance_m = p.distance_m;
      s.decisive_separation_m = p.separation_m;
      s.decisive_label = (p.object_id >= 0 ? "human " + std::to_string(p.object_id)
                                           : "occlusion " + std::to_string(-1 - p.object_id)) +
                         " - " + p.robot_circle;
    }
  }
  if (truth_ && fresh(truth_->utime, now)) {
    for (const auto& h : truth_->humans) s.truth_humans.push_back({h.id, {h.x_m, h.y_m}});
    s.truth_tcp = core::Point2{truth_->tcp_x_m, truth_->tcp_y_m};
    if (truth_->min_distance_m >= 0) s.truth_min_distance_m = truth_->min_distance_m;
    s.tcp_speed_m_s = truth_->tcp_speed_m_s;
  }
  return s;
}

}  // namespace ssm::tools
