#include "ssm_monitor/lcm_convert.hpp"

#include <algorithm>

namespace ssm::monitor {

core::TracksInput from_lcm(const ssm::track_list_t& msg) {
  core::TracksInput t;
  t.utime = msg.utime;
  switch (msg.status) {
    case ssm::track_list_t::STATUS_OK: t.status = core::TrackerStatus::kOk; break;
    case ssm::track_list_t::STATUS_DEGRADED: t.status = core::TrackerStatus::kDegraded; break;
    default: t.status = core::TrackerStatus::kFault; break;
  }
  t.status_text = msg.status_text;
  if (msg.status != ssm::track_list_t::STATUS_OK && msg.status != ssm::track_list_t::STATUS_DEGRADED &&
      msg.status != ssm::track_list_t::STATUS_FAULT)
    t.status_text = "unknown tracker status " + std::to_string(msg.status) + ": " + msg.status_text;
  t.tracks.reserve(msg.tracks.size());
  for (const auto& m : msg.tracks) {
    core::TrackInput tr;
    tr.id = m.id;
    tr.position = {m.x_m, m.y_m};
    tr.velocity = {m.vx_m_s, m.vy_m_s};
    tr.radius_m = m.radius_m;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) tr.covariance(i, j) = m.covariance[i][j];
    t.tracks.push_back(tr);
  }
  return t;
}

core::RobotInput from_lcm(const ssm::robot_circles_t& msg) {
  core::RobotInput r;
  r.utime = msg.utime;
  r.commanded_speed_m_s = msg.commanded_speed_m_s;
  r.circles.reserve(msg.circles.size());
  for (const auto& c : msg.circles)
    r.circles.push_back({c.name, {c.x_m, c.y_m}, {c.vx_m_s, c.vy_m_s}, c.radius_m});
  return r;
}

core::OcclusionInput from_lcm(const ssm::occlusion_map_t& msg) {
  core::OcclusionInput o;
  o.utime = msg.utime;
  o.regions.reserve(msg.polygons.size());
  for (const auto& p : msg.polygons) {
    core::OccludedRegion reg;
    reg.dynamic = p.kind == ssm::polygon_t::KIND_DYNAMIC;
    const std::size_t n = std::min(p.x_m.size(), p.y_m.size());
    reg.polygon.reserve(n);
    for (std::size_t i = 0; i < n; ++i) reg.polygon.push_back({p.x_m[i], p.y_m[i]});
    o.regions.push_back(std::move(reg));
  }
  return o;
}

ssm::ssm_status_t to_lcm(const core::Decision& d, core::SeparationMode mode, core::TimeUs utime) {
  ssm::ssm_status_t s;
  s.utime = utime;
  s.mode = static_cast<int8_t>(mode);
  s.state = ssm::ssm_status_t::STATE_STOP;  // OP_* and STATE_* number differently: mapped here
  switch (d.command.op) {
    case core::CommandOp::kResume: s.state = ssm::ssm_status_t::STATE_RUN; break;
    case core::CommandOp::kSlow: s.state = ssm::ssm_status_t::STATE_SLOW; break;
    case core::CommandOp::kStop: s.state = ssm::ssm_status_t::STATE_STOP; break;
  }
  s.speed_limit_m_s = d.command.op == core::CommandOp::kSlow   ? d.command.limit_m_s
                      : d.command.op == core::CommandOp::kStop ? 0.0
                                                               : d.programmed_speed_m_s;
  s.reason = d.reason;
  s.decisive_pair = d.decisive_pair;
  s.min_margin_m = d.min_margin_m;
  s.tracks_age_s = d.ages.tracks_s;
  s.robot_age_s = d.ages.robot_s;
  s.occlusion_age_s = d.ages.occlusion_s;
  s.npairs = static_cast<int32_t>(d.pairs.size());
  s.pairs.resize(d.pairs.size());
  for (std::size_t i = 0; i < d.pairs.size(); ++i) {
    const core::PairReport& p = d.pairs[i];
    ssm::separation_pair_t& o = s.pairs[i];
    o.object_id = p.object_id;
    o.robot_circle = p.robot_circle;
    o.distance_m = p.distance_m;
    o.separation_m = p.terms.separation_m;
    o.human_term_m = p.terms.human_term_m;
    o.robot_term_m = p.terms.robot_term_m;
    o.braking_m = p.terms.braking_m;
    o.intrusion_m = p.terms.intrusion_m;
    o.uncertainty_m = p.uncertainty_m;
    o.k_h_m_s = p.terms.k_h_m_s;
    o.k_r_m_s = p.terms.k_r_m_s;
    o.t_b_s = p.terms.t_b_s;
    o.closing_speed_m_s = p.closing_speed_m_s;
    o.time_to_contact_s = p.time_to_contact_s;
    o.danger_index = p.has_danger ? p.danger.weighted : -1.0;
    o.di_distance = p.has_danger ? p.danger.distance : -1.0;
    o.di_force = p.has_danger ? p.danger.force : -1.0;
    o.di_accel = p.has_danger ? p.danger.accel : -1.0;
  }
  return s;
}

}  // namespace ssm::monitor
