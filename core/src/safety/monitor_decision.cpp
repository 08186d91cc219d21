#include "ssm/core/safety/monitor_decision.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "ssm/core/safety/occlusion_policy.hpp"
#include "ssm/core/safety/separation_modes.hpp"

namespace ssm::core::inline safety {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string fmt(const char* f, auto... args) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, args...);
  return buf;
}

HumanSample sample_of(const TrackInput& t, double age_s) {
  HumanSample h;
  h.position = t.position;
  h.velocity = t.velocity;
  h.radius_m = t.radius_m;
  h.position_cov = t.covariance.topLeftCorner<2, 2>();
  h.velocity_cov = t.covariance.bottomRightCorner<2, 2>();
  h.age_s = std::max(0.0, age_s);
  return h;
}

std::string pair_name(const PairReport& p) {
  return p.occluded ? fmt("occluded region %d / %s", -1 - p.object_id, p.robot_circle.c_str())
                    : fmt("object %d / %s", p.object_id, p.robot_circle.c_str());
}

class Evaluator {
 public:
  Evaluator(const MonitorConfig& cfg, double prev_allowed) : cfg_(cfg), prev_allowed_(prev_allowed) {}
  SpeedChange change_for(double v) const {
    return v > prev_allowed_ ? SpeedChange::kRelease
                             : (v == prev_allowed_ ? SpeedChange::kSame : SpeedChange::kReduction);
  }
  double hysteresis(SpeedChange c) const { return c == SpeedChange::kRelease ? cfg_.hysteresis_m : 0.0; }
  // Whether every pair keeps D - S >= the required margin at cap v.
  bool cap_ok(const std::vector<PairReport>& pairs, double v) const {
    const SpeedChange ch = change_for(v);
    const double h = hysteresis(ch);
    for (const auto& w : pairs) {
      const double k_r = robot_speed(cfg_.mode, w.basis.robot_measured_m_s, v, ch);
      if (w.basis.geom.distance_m - pair_separation(cfg_, w.basis, k_r).separation_m < h) return false;
    }
    return true;
  }

 private:
  const MonitorConfig& cfg_;
  double prev_allowed_;
};

}  // namespace

MonitorState decide(const MonitorConfig& cfg, const MonitorInputs& in, TimeUs now_us,
                    const MonitorState& prev, Decision& out) {
  out.pairs.clear();
  out.reason.clear();
  out.robot_circle.clear();
  out.object_id = -1;
  out.decisive_pair = -1;
  out.min_margin_m = kInf;
  out.failsafe = false;
  out.holding = false;
  out.hold_remaining_s = 0.0;
  out.ages = input_ages(in, now_us);
  out.programmed_speed_m_s = in.robot ? in.robot->commanded_speed_m_s : 0.0;

  if (auto why = failsafe_reason(cfg, in, now_us)) {
    out.failsafe = true;
    out.target = out.command = {CommandOp::kStop, 0.0};
    out.reason = "stop: " + *why;
    MonitorState next;
    next.release = apply_release_hold(prev.release, out.target, now_us, s_to_us(cfg.hold_time_s)).next;
    next.tracker_was_degraded = in.tracks && in.tracks->status == TrackerStatus::kDegraded;
    return next;
  }

  const TracksInput& tracks = *in.tracks;
  const RobotInput& robot = *in.robot;
  const bool degraded = tracks.status == TrackerStatus::kDegraded;
  const double extra = degraded ? cfg.degraded_extra_margin_m : 0.0;
  const double v_full = robot.commanded_speed_m_s;
  const double prev_allowed = allowed_speed(prev.release.in_force);
  const Evaluator ev(cfg, prev_allowed);
  const SpeedChange run_change = prev.release.in_force.op == CommandOp::kResume
                                     ? SpeedChange::kSame
                                     : SpeedChange::kRelease;
  const double run_h = ev.hysteresis(run_change);

  // Pairs: every track and every relevant occluded region against every circle.
  const double robot_age = std::max(0.0, out.ages.robot_s);
  for (const auto& c : robot.circles)
    for (const auto& t : tracks.tracks) {
      PairReport& r = out.pairs.emplace_back();
      r.basis = pair_basis(cfg, sample_of(t, out.ages.tracks_s), c.position, c.velocity, c.radius_m,
                           robot_age, extra);
      r.object_id = t.id;
      r.robot_circle = c.name;
    }
  if (needs_occlusion(cfg)) {
    const double occ_age = std::max(0.0, out.ages.occlusion_s);
    const auto& regions = in.occlusion->regions;
    for (std::size_t i = 0; i < regions.size(); ++i) {
      const auto part = relevant_part(cfg, regions[i].polygon);
      if (!part) continue;
      for (const auto& c : robot.circles) {
        PairReport& r = out.pairs.emplace_back();
        r.basis = pair_basis(cfg, unseen_person(*part, c.position, occ_age), c.position,
                             c.velocity, c.radius_m, robot_age, 0.0);
        r.object_id = -1 - static_cast<std::int32_t>(i);
        r.robot_circle = c.name;
        r.occluded = true;
      }
    }
  }

  // Every pair at the programmed speed: the explanation, and the RESUME test.
  double global_cap = degraded ? cfg.degraded_max_speed_m_s : kInf;
  bool di_capped = false;
  bool run_ok = true;
  int stop_pair = -1;
  double cap_strict = kInf, cap_hyst = kInf;
  const bool stop_policy = cfg.occlusion_policy == OcclusionPolicy::kStop;
  for (std::size_t i = 0; i < out.pairs.size(); ++i) {
    PairReport& r = out.pairs[i];
    const PairBasis& b = r.basis;
    const double k_r = robot_speed(cfg.mode, b.robot_measured_m_s, v_full, run_change);
    r.distance_m = b.geom.distance_m;
    r.terms = pair_separation(cfg, b, k_r);
    r.uncertainty_m = pair_uncertainty_m(cfg, b, k_r, r.terms);
    r.closing_speed_m_s = b.geom.closing_m_s;
    r.time_to_contact_s = b.geom.time_to_contact_s;
    r.margin_m = r.distance_m - r.terms.separation_m;
    r.max_speed_m_s = pair_max_speed(cfg, b, r.distance_m).value_or(0.0);
    cap_strict = std::min(cap_strict, r.max_speed_m_s);
    cap_hyst = std::min(cap_hyst, pair_max_speed(cfg, b, r.distance_m - cfg.hysteresis_m).value_or(0.0));
    if (r.margin_m < out.min_margin_m) {
      out.min_margin_m = r.margin_m;
      out.decisive_pair = static_cast<int>(i);
    }
    const bool ok = r.margin_m >= run_h;
    run_ok = run_ok && ok;
    if (!ok && r.occluded && stop_policy && (stop_pair < 0 || r.margin_m < out.pairs[stop_pair].margin_m))
      stop_pair = static_cast<int>(i);
    if (cfg.danger.enabled && !r.occluded) {
      DangerParams dp = cfg.danger.params;
      if (cfg.danger.mass_matrix_kg) {
        const auto m_u = effective_mass_kg(*cfg.danger.mass_matrix_kg, {b.geom.u.x_m, b.geom.u.y_m, 0.0});
        dp.impact.robot_mass_kg = m_u.value_or(cfg.danger.mass_matrix_kg->diagonal().maxCoeff());
      }
      r.has_danger = true;
      r.danger = danger_indices(dp, k_r, r.distance_m);
      if (cfg.danger.use_as_slow_cap && r.danger.max_speed_weighted_m_s < global_cap) {
        global_cap = r.danger.max_speed_weighted_m_s;
        di_capped = true;
      }
    }
  }
  if (out.decisive_pair >= 0) {
    const PairReport& d = out.pairs[out.decisive_pair];
    out.object_id = d.object_id;
    out.robot_circle = d.robot_circle;
  }
  const std::string why_cap = di_capped ? "danger index" : "tracker degraded";

  // Candidates from least to most restrictive.
  if (degraded && !prev.tracker_was_degraded) {
    // A scanner was just lost: whoever it alone saw may be anywhere in its old
    // view. Stop now; the degraded release (extra margin, cap) waits for the hold.
    out.target = {CommandOp::kStop, 0.0};
    out.reason = "stop: tracker degraded (" + tracks.status_text + "), release after the hold";
  } else if (stop_pair >= 0) {
    const PairReport& d = out.pairs[stop_pair];
    out.target = {CommandOp::kStop, 0.0};
    out.decisive_pair = stop_pair;
    out.object_id = d.object_id;
    out.robot_circle = d.robot_circle;
    out.reason = fmt("stop: %s D %.2f m < S %.2f m (occlusion policy stop)", pair_name(d).c_str(),
                     d.distance_m, d.terms.separation_m);
  } else if (run_ok && v_full <= global_cap) {
    out.target = {CommandOp::kResume, 0.0};
    out.reason = out.decisive_pair < 0
                     ? std::string("resume: no objects")
                     : fmt("resume: min margin %.2f m (%s)", out.min_margin_m,
                           pair_name(out.pairs[out.decisive_pair]).c_str());
  } else {
    double chosen = -1.0;
    const double top = std::min(v_full, global_cap);
    if (cfg.slow_enabled) {
      if (cfg.slow_caps_m_s.empty()) {
        double c = cap_strict <= prev_allowed ? cap_strict : std::max(prev_allowed, cap_hyst);
        // 1 nm/s below the root so that rounding cannot fail the check at D = S.
        c = std::min(c - 1e-9, top);
        if (c >= cfg.slow_min_cap_m_s && ev.cap_ok(out.pairs, c)) chosen = c;
      } else {
        for (double c : cfg.slow_caps_m_s)
          if (c <= top && c >= cfg.slow_min_cap_m_s && ev.cap_ok(out.pairs, c)) {
            chosen = c;
            break;
          }
      }
    }
    const std::string who = out.decisive_pair < 0 ? why_cap : pair_name(out.pairs[out.decisive_pair]);
    const double d_m = out.decisive_pair < 0 ? 0.0 : out.pairs[out.decisive_pair].distance_m;
    const double s_m = out.decisive_pair < 0 ? 0.0 : out.pairs[out.decisive_pair].terms.separation_m;
    if (chosen > 0.0) {
      out.target = {CommandOp::kSlow, chosen};
      out.reason = run_ok ? fmt("slow %.3f m/s: %s", chosen, why_cap.c_str())
                          : fmt("slow %.3f m/s: %s D %.2f m < S %.2f m + margin at %.2f m/s", chosen,
                                who.c_str(), d_m, s_m, v_full);
    } else {
      out.target = {CommandOp::kStop, 0.0};
      out.reason = run_ok ? fmt("stop: %s allows no slow cap", why_cap.c_str())
                          : fmt("stop: %s D %.2f m < S %.2f m, no slow cap keeps S below D",
                                who.c_str(), d_m, s_m);
    }
  }

  const ReleaseResult rr = apply_release_hold(prev.release, out.target, now_us, s_to_us(cfg.hold_time_s));
  out.command = rr.next.in_force;
  out.holding = rr.holding;
  out.hold_remaining_s = rr.hold_remaining_s;
  if (rr.holding) {
    out.reason = fmt("hold %.2f s before release: ", rr.hold_remaining_s) + out.reason;
  } else if (!(out.command == out.target)) {
    // Released to the most restrictive target seen during the hold; the less
    // restrictive one wanted now starts its own hold.
    out.reason = (out.command.op == CommandOp::kSlow
                      ? fmt("slow %.3f m/s after the hold (the lowest target during it); now: ",
                            out.command.limit_m_s)
                      : std::string("released after the hold to the lowest target during it; now: ")) +
                 out.reason;
  }
  return {rr.next, degraded};
}

}  // namespace ssm::core::safety
