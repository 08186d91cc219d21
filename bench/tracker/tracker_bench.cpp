// Tracker benchmarks. Frames: two 1081-beam scans of the NIST cell (ray cast)
// with 0, 3 or 10 people each walking a 0.5 m circle (200 frames per lap at
// 25 Hz, cycled, so tracks stay alive). Per-frame p50/p99 are reported as
// counters (microseconds) from individually timed iterations.
//   build/bin/tracker_bench --benchmark_min_time=2
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "implementations.hpp"
#include "retrack.hpp"
#include "ssm/core/occlusion.hpp"
#include "ssm/core/scan_synth.hpp"
#include "ssm/core/track_metrics.hpp"
#include "ssm/core/tracker_pipeline.hpp"
#include "ssm/laser_scan_t.hpp"
#include "ssm/logger/log_writer.hpp"
#include "tracker_config.hpp"

namespace {

using namespace ssm;
constexpr int kLap = 200;
constexpr core::TimeUs kT0 = 1'700'000'000'000'000;

tracker::TrackerConfig config() {
  return tracker::load_tracker_config(std::string(SSM_SOURCE_DIR) + "/config/tracker/nist.yaml");
}

core::Background empty_background(const core::CellConfig& cell) {
  core::BackgroundRecorder rec(cell);
  for (const auto& s : cell.scanners) rec.add(core::synth_scan(s, core::cell_scene(cell), 0));
  return rec.result();
}

core::SynthScene people_at(int n, int k) {
  static const core::Point2 centres[10] = {{-3, -2.8}, {0, 2.8}, {3, -2.8}, {-1.5, 2.8}, {1.5, -2.8},
                                           {-3, 2.8},  {0, -2.8}, {3, 2.8}, {-1.5, -2.8}, {1.5, 2.8}};
  core::SynthScene s;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * std::numbers::pi * (k % kLap) / kLap + i;
    core::add_person(s, centres[i] + 0.5 * core::Point2{std::cos(a), std::sin(a)}, a + std::numbers::pi / 2);
  }
  return s;
}

std::vector<core::Frame> frames(const core::CellConfig& cell, int people) {
  std::vector<core::Frame> v;
  for (int k = 0; k < kLap; ++k) {
    core::SynthScene scene = core::cell_scene(cell);
    const auto p = people_at(people, k);
    scene.circles.insert(scene.circles.end(), p.circles.begin(), p.circles.end());
    core::Frame f;
    for (const auto& s : cell.scanners) f.scans.emplace_back(core::synth_scan(s, scene, 0));
    v.push_back(std::move(f));
  }
  return v;
}

void report(benchmark::State& state, std::vector<double>& us) {
  state.counters["p50_us"] = core::percentile(us, 50);
  state.counters["p99_us"] = core::percentile(us, 99);
}

// Tracking only (dynamic occlusion off): the per-frame pipeline of one implementation.
void BM_Frame(benchmark::State& state, const std::string& impl) {
  auto cfg = config();
  cfg.pipeline.occlusion_every_n_frames = 0;
  const int people = static_cast<int>(state.range(0));
  auto fr = frames(cfg.cell, people);
  core::TrackerPipeline pipe(cfg.cell, empty_background(cfg.cell), cfg.pipeline,
                             tracker::tracker_implementations().create(impl, cfg.pipeline.cluster));
  std::vector<double> us;
  long long k = 0;
  for (auto _ : state) {
    core::Frame& f = fr[k % kLap];
    f.stamp_us = kT0 + k * 40'000;
    const auto t0 = std::chrono::steady_clock::now();
    const auto& out = pipe.process(f);
    benchmark::DoNotOptimize(out.humans.data());
    us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
    ++k;
  }
  state.counters["tracks"] = static_cast<double>(pipe.tracks().size());
  report(state, us);
}
BENCHMARK_CAPTURE(BM_Frame, legs, std::string("legs"))->Arg(0)->Arg(3)->Arg(10)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Frame, pcl, std::string("pcl"))->Arg(0)->Arg(3)->Arg(10)->Unit(benchmark::kMicrosecond);

// Dynamic occlusion polygons of one frame (both scanners, protected area, minus static).
void BM_DynamicOcclusion(benchmark::State& state) {
  const auto cfg = config();
  const int people = static_cast<int>(state.range(0));
  const auto fr = frames(cfg.cell, people);
  const auto bg = empty_background(cfg.cell);
  std::vector<core::ScanProjector> proj;
  for (const auto& s : cfg.cell.scanners) proj.emplace_back(s);
  std::vector<core::ScannerView> bgv;
  for (std::size_t i = 0; i < proj.size(); ++i) bgv.push_back({&proj[i], &bg.scanners[i].ranges_m});
  std::vector<double> us;
  long long k = 0;
  double polys = 0;
  for (auto _ : state) {
    const auto& f = fr[k % kLap];
    std::vector<core::ScannerView> now;
    for (std::size_t i = 0; i < proj.size(); ++i) now.push_back({&proj[i], &f.scans[i]->ranges_m});
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = core::occluded_regions(now, cfg.cell.protected_area, cfg.pipeline.occlusion, &bgv);
    us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
    polys = static_cast<double>(r.size());
    ++k;
  }
  state.counters["polygons"] = polys;
  report(state, us);
}
BENCHMARK(BM_DynamicOcclusion)->Arg(0)->Arg(3)->Arg(10)->Unit(benchmark::kMicrosecond);

// Offline re-tracking of a 20 s log (2 scanners at 25 Hz, 3 people, truth at 100 Hz).
// Counter speed_x = log seconds per wall second. Arg: dynamic occlusion every N frames (0 = off).
const std::filesystem::path& bench_log() {
  static const std::filesystem::path file = [] {
    const auto cfg = config();
    auto p = std::filesystem::temp_directory_path() / ("ssm_tracker_bench_" + std::to_string(getpid()) + ".lcm");
    std::filesystem::remove(p);
    logger::LogWriter w(p);
    std::vector<uint8_t> b;
    for (int k = 0; k < 500; ++k) {
      const core::TimeUs t = kT0 + k * 40'000;
      core::SynthScene scene = core::cell_scene(cfg.cell);
      if (k >= 25) {
        const auto pp = people_at(3, k);
        scene.circles.insert(scene.circles.end(), pp.circles.begin(), pp.circles.end());
      }
      for (const auto& s : cfg.cell.scanners) {
        const core::Scan sc = core::synth_scan(s, scene, t);
        ssm::laser_scan_t m{};
        m.utime = t;
        m.scanner_id = s.id;
        m.angle_min_rad = sc.angle_min_rad;
        m.angle_increment_rad = sc.angle_increment_rad;
        m.range_max_m = s.range_max_m;
        m.nranges = static_cast<int32_t>(sc.ranges_m.size());
        m.ranges_m = sc.ranges_m;
        b.resize(static_cast<std::size_t>(m.getEncodedSize()));
        m.encode(b.data(), 0, static_cast<int>(b.size()));
        w.write("SCAN_" + s.id, t + 1000, b.data(), b.size());
      }
    }
    return p;
  }();
  return file;
}

void BM_Retrack(benchmark::State& state) {
  tools::RetrackOptions o;
  o.config = config();
  o.config.pipeline.occlusion_every_n_frames = static_cast<int>(state.range(0));
  o.log = bench_log();
  o.background_frames = 20;
  const auto out = std::filesystem::temp_directory_path() / ("ssm_tracker_bench_out_" + std::to_string(getpid()) + ".lcm");
  double speed = 0;
  for (auto _ : state) {
    std::filesystem::remove(out);
    o.out = out;
    const auto s = tools::run_retrack(o);
    speed = s.speed_x;
  }
  std::filesystem::remove(out);
  state.counters["speed_x"] = speed;
}
BENCHMARK(BM_Retrack)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
