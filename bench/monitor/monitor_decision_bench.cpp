// core::decide for 10 humans x 4 robot circles (target <= 20 us).
// Config as config/ssm_monitor/nist.yaml (slow caps list, hysteresis, hold);
// humans 1.5-5 m away and walking, so every decision evaluates slow caps too.
// Run: build/bin/bench_monitor_decision
#include <benchmark/benchmark.h>

#include <cmath>

#include "ssm/core/safety/command_gate.hpp"
#include "ssm/core/safety/monitor_decision.hpp"

namespace {

using namespace ssm::core;

constexpr TimeUs kNow = 1'700'000'000'000'000;

MonitorConfig nist_like(SeparationMode mode, bool danger, OcclusionPolicy occ) {
  MonitorConfig c;
  c.mode = mode;
  c.t_r_s = 0.41;
  c.a_m_s2 = 5.0;
  c.c_h_m = 0.9;
  c.c_r_m = 0.25;
  c.k_h_static_m_s = 2.0;
  c.human_speed_floor_m_s = 0.2;
  c.k_sigma = 2.0;
  c.hysteresis_m = 0.2;
  c.hold_time_s = 1.0;
  c.max_future_skew_s = 0.05;
  c.tracks_timeout_s = 0.5;
  c.robot_timeout_s = 0.2;
  c.occlusion_timeout_s = 0.5;
  c.slow_caps_m_s = {1.5, 1.0, 0.75, 0.5, 0.35, 0.25, 0.15, 0.1};
  c.slow_min_cap_m_s = 0.1;
  c.degraded_extra_margin_m = 0.3;
  c.degraded_max_speed_m_s = 0.25;
  c.occlusion_policy = occ;
  c.occlusion_min_area_m2 = 0.05;
  c.protected_area = {{-2.4, -4.5}, {2.4, -4.5}, {2.4, 4.5}, {-2.4, 4.5}};
  if (danger) {
    c.danger.enabled = true;
    c.danger.params.weight_distance = 0.4;
    c.danger.params.weight_force = 0.3;
    c.danger.params.weight_accel = 0.3;
    c.danger.params.stop_time_s = 0.51;
    c.danger.params.critical_force_n = 130.0;
    c.danger.params.critical_accel_m_s2 = critical_accel_from_hic(250.0, 0.025);
    c.danger.params.impact = {20.0, 5.0, 250000.0, 0.025};
  }
  return c;
}

struct Inputs {
  TracksInput tracks;
  RobotInput robot;
  OcclusionInput occlusion;
};

Inputs make_inputs(int humans, double near_m = 1.5) {
  Inputs in;
  in.tracks.utime = kNow - 220'000;  // the scanners' latency
  for (int i = 0; i < humans; ++i) {
    TrackInput t;
    t.id = i + 1;
    const double ang = 0.6 * i, r = near_m + 0.35 * i;
    t.position = {r * std::cos(ang), r * std::sin(ang)};
    t.velocity = {-0.8 * std::cos(ang), -0.8 * std::sin(ang) + 0.1};
    t.radius_m = 0.25;
    t.covariance = Eigen::Matrix4d::Identity() * 0.004;
    t.covariance(2, 2) = t.covariance(3, 3) = 0.02;
    in.tracks.tracks.push_back(t);
  }
  in.robot.utime = kNow - 8'000;
  in.robot.commanded_speed_m_s = 1.0;
  const char* names[] = {"tool", "forearm", "elbow", "base"};
  for (int k = 0; k < 4; ++k)
    in.robot.circles.push_back({names[k], {0.1 * k - 0.2, -0.03 * k}, {1.0, 0.0}, 0.1 + 0.03 * k});
  in.occlusion.utime = kNow - 220'000;
  // Two hidden regions behind people (dynamic) inside the protected area.
  // (Further out when everyone is far, so that they do not force a stop.)
  const double dy = near_m > 3.0 ? 1.5 : 0.0;
  in.occlusion.regions.push_back({true, {{1.0, 2.0 + dy}, {1.6, 2.0 + dy}, {1.6, 2.8 + dy}, {1.0, 2.8 + dy}}});
  in.occlusion.regions.push_back({true, {{-1.8, -2.5 - dy}, {-1.2, -2.5 - dy}, {-1.3, -3.4 - dy}}});
  return in;
}

void run(benchmark::State& state, const MonitorConfig& cfg, double near_m = 1.5) {
  const Inputs in = make_inputs(static_cast<int>(state.range(0)), near_m);
  const MonitorInputs mi{&in.tracks, &in.robot, &in.occlusion};
  MonitorState rs;
  rs.release.in_force = {CommandOp::kResume, 0.0};
  Decision out;
  for (auto _ : state) {
    MonitorState next = decide(cfg, mi, kNow, rs, out);
    benchmark::DoNotOptimize(next);
    benchmark::DoNotOptimize(out.command);
  }
  state.counters["pairs"] = static_cast<double>(out.pairs.size());
  state.SetLabel(std::string(to_string(out.target.op)));
}

void BM_DecideStatic(benchmark::State& s) { run(s, nist_like(SeparationMode::kStatic, false, OcclusionPolicy::kIgnore)); }
void BM_DecideDynamic(benchmark::State& s) { run(s, nist_like(SeparationMode::kDynamic, false, OcclusionPolicy::kIgnore)); }
void BM_DecideDirectional(benchmark::State& s) {
  run(s, nist_like(SeparationMode::kDirectional, false, OcclusionPolicy::kIgnore));
}
// As shipped: dynamic, danger index in the status, occlusion policy slow with two regions.
void BM_DecideNistConfig(benchmark::State& s) { run(s, nist_like(SeparationMode::kDynamic, true, OcclusionPolicy::kSlow)); }

// Everyone far (5 m and more): RESUME, the cheap path.
void BM_DecideNistConfigClear(benchmark::State& s) {
  run(s, nist_like(SeparationMode::kDynamic, true, OcclusionPolicy::kSlow), 5.0);
}

BENCHMARK(BM_DecideStatic)->Arg(10);
BENCHMARK(BM_DecideDynamic)->Arg(10);
BENCHMARK(BM_DecideDirectional)->Arg(10);
BENCHMARK(BM_DecideNistConfig)->Arg(1)->Arg(10);
BENCHMARK(BM_DecideNistConfigClear)->Arg(10);

}  // namespace

BENCHMARK_MAIN();
