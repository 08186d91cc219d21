#include "ssm/core/safety/monitor_failsafe.hpp"

#include <cmath>
#include <cstdio>

namespace ssm::core::inline safety {

namespace {

std::string fmt(const char* f, auto... args) {
  char buf[200];
  std::snprintf(buf, sizeof buf, f, args...);
  return buf;
}

bool finite(Point2 p) { return std::isfinite(p.x_m) && std::isfinite(p.y_m); }
bool finite(Velocity2 v) { return std::isfinite(v.vx_m_s) && std::isfinite(v.vy_m_s); }

std::optional<std::string> check_time(const char* what, TimeUs utime, TimeUs now_us, double timeout_s,
                                      double skew_s) {
  const double age_s = us_to_s(now_us - utime);
  if (age_s < -skew_s) return fmt("%s from the future: utime %.3f s ahead of now", what, -age_s);
  if (age_s > timeout_s) return fmt("%s stale: age %.3f s > timeout %.3f s", what, age_s, timeout_s);
  return std::nullopt;
}

std::optional<std::string> check_tracks(const TracksInput& t) {
  for (const auto& tr : t.tracks) {
    if (!finite(tr.position) || !finite(tr.velocity) || !std::isfinite(tr.radius_m) ||
        !tr.covariance.allFinite())
      return fmt("non-finite value in track %d", tr.id);
    if (tr.radius_m < 0.0) return fmt("contradictory track %d: negative radius %.3f m", tr.id, tr.radius_m);
    for (int i = 0; i < 4; ++i)
      if (tr.covariance(i, i) < 0.0) return fmt("contradictory track %d: negative variance", tr.id);
    if ((tr.covariance - tr.covariance.transpose()).cwiseAbs().maxCoeff() >
        1e-9 * (1.0 + tr.covariance.cwiseAbs().maxCoeff()))
      return fmt("contradictory track %d: covariance not symmetric", tr.id);
  }
  return std::nullopt;
}

std::optional<std::string> check_robot(const RobotInput& r) {
  if (!std::isfinite(r.commanded_speed_m_s)) return std::string("non-finite commanded speed");
  if (r.commanded_speed_m_s < 0.0) return std::string("contradictory robot: negative commanded speed");
  if (r.circles.empty()) return std::string("contradictory robot: no robot circles");
  for (const auto& c : r.circles) {
    if (!finite(c.position) || !finite(c.velocity) || !std::isfinite(c.radius_m))
      return "non-finite value in robot circle '" + c.name + "'";
    if (c.radius_m < 0.0) return "contradictory robot circle '" + c.name + "': negative radius";
  }
  return std::nullopt;
}

std::optional<std::string> check_occlusion(const OcclusionInput& o) {
  for (std::size_t i = 0; i < o.regions.size(); ++i) {
    const auto& poly = o.regions[i].polygon;
    for (const auto& p : poly)
      if (!finite(p)) return fmt("non-finite vertex in occluded region %zu", i);
    if (poly.size() < 3) return fmt("contradictory occluded region %zu: %zu vertices", i, poly.size());
  }
  return std::nullopt;
}

}  // namespace

InputAges input_ages(const MonitorInputs& in, TimeUs now_us) {
  InputAges a;
  if (in.tracks) a.tracks_s = us_to_s(now_us - in.tracks->utime);
  if (in.robot) a.robot_s = us_to_s(now_us - in.robot->utime);
  if (in.occlusion) a.occlusion_s = us_to_s(now_us - in.occlusion->utime);
  return a;
}

bool needs_occlusion(const MonitorConfig& cfg) { return cfg.occlusion_policy != OcclusionPolicy::kIgnore; }

std::optional<std::string> failsafe_reason(const MonitorConfig& cfg, const MonitorInputs& in,
                                           TimeUs now_us) {
  if (const std::string bad = validate(cfg); !bad.empty()) return "invalid config: " + bad;
  if (!in.channel_faults.empty()) return in.channel_faults.front();
  if (!in.tracks) return std::string("start-up: no tracks received yet");
  if (!in.robot) return std::string("start-up: no robot circles received yet");
  if (needs_occlusion(cfg) && !in.occlusion) return std::string("start-up: no occlusion map received yet");
  if (in.tracks->status == TrackerStatus::kFault)
    return "tracker fault: " + (in.tracks->status_text.empty() ? std::string("(no text)") : in.tracks->status_text);
  const double skew = cfg.max_future_skew_s;
  if (auto r = check_time("tracks", in.tracks->utime, now_us, cfg.tracks_timeout_s, skew)) return r;
  if (auto r = check_time("robot circles", in.robot->utime, now_us, cfg.robot_timeout_s, skew)) return r;
  if (needs_occlusion(cfg))
    if (auto r = check_time("occlusion map", in.occlusion->utime, now_us, cfg.occlusion_timeout_s, skew))
      return r;
  if (auto r = check_tracks(*in.tracks)) return r;
  if (auto r = check_robot(*in.robot)) return r;
  if (needs_occlusion(cfg))
    if (auto r = check_occlusion(*in.occlusion)) return r;
  return std::nullopt;
}

}  // namespace ssm::core::safety
