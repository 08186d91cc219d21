// Tracker benchmarks. Frames: two 1081-beam scans of the NIST cell (ray cast)
// with 0, 3 or 10 people each walking a 0.5 m circle (200 frames per lap at
// 25 Hz, cycled, so tracks stay alive). Per-frame p50/p99 are reported as
// counters (microseconds) from individually timed iterations.
//   build/bin/tracker_bench --benchmark_min_time=2
#include <benchmark/benchmark.h>

#include <chrono>
#include <ctime>
#include <cmath>
#include <filesystem>
#include <algorithm>
#include <iterator>
#include <numbers>
#include <cstdlib>
#include <memory>
#include <random>

#include "implementations.hpp"
#include "lcm_convert.hpp"
#include "retrack.hpp"
#include "ssm/core/tracking/occlusion.hpp"
#include "ssm/core/sim/human_motion.hpp"
#include "ssm/core/sim/scan_synth.hpp"
#include "ssm/core/evaluation/track_metrics.hpp"
#include "ssm/core/tracking/leg_classifier.hpp"
#include "ssm/core/tracking/tracker_pipeline.hpp"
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
    benchmark::DoNotOptimize(out.legs.data());
    us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
    ++k;
  }
  state.counters["tracks"] = static_cast<double>(pipe.tracks().size());
  report(state, us);
}
BENCHMARK_CAPTURE(BM_Frame, legs, std::string("legs"))->Arg(0)->Arg(3)->Arg(10)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Frame, pcl, std::string("pcl"))->Arg(0)->Arg(3)->Arg(10)->Unit(benchmark::kMicrosecond);

// Walkers (the simulator's gait: feet alternating stance and swing), each
// walking back and forth along its own line across the cell at 1.0-2.0 m/s;
// one lap is 8 s (200 frames at 25 Hz), there and back, so tracks live on
// across the cycle. They hide each other from the scanners on the rail.
core::SynthScene walkers_at(int n, int k) {
  static const double ys[10] = {-3.6, 3.6, -2.8, 2.8, -2.0, 2.0, -1.2, 1.2, -0.6, 0.6};
  static const double half_m[10] = {2.0, 3.0, 4.0, 2.5, 3.5, 2.0, 3.0, 4.0, 2.5, 3.5};  // 1.0 .. 2.0 m/s
  core::SynthScene s;
  const double t = 0.04 * (k % kLap);
  for (int i = 0; i < n; ++i) {
    core::HumanSpec h;
    h.id = i;
    h.kind = core::HumanKind::kWalker;
    h.leg_radius_m = 0.06;
    h.leg_spacing_m = 0.2;
    const double x0 = (i % 2 == 0 ? -1.0 : 1.0) * half_m[i];
    h.path = {{0.0, {x0, ys[i]}}, {4.0, {-x0, ys[i]}}, {8.0, {x0, ys[i]}}};
    for (const auto& leg : core::human_state_at(h, t).legs) s.circles.push_back(leg);
  }
  return s;
}

std::vector<core::Frame> walker_frames(const core::CellConfig& cell, int people) {
  std::vector<core::Frame> v;
  for (int k = 0; k < kLap; ++k) {
    core::SynthScene scene = core::cell_scene(cell);
    const auto p = walkers_at(people, k);
    scene.circles.insert(scene.circles.end(), p.circles.begin(), p.circles.end());
    core::Frame f;
    for (const auto& s : cell.scanners) f.scans.emplace_back(core::synth_scan(s, scene, 0));
    v.push_back(std::move(f));
  }
  return v;
}

std::shared_ptr<const core::LegClassifier> bench_classifier();

// The per-frame pipeline on walkers (dynamic occlusion off), as BM_Frame;
// `classify`: the leg classifier scores every cluster (bench_classifier).
void BM_FrameWalkers(benchmark::State& state, const std::string& impl, bool classify) {
  auto cfg = config();
  cfg.pipeline.occlusion_every_n_frames = 0;
  if (classify) cfg.pipeline.legs.classifier = bench_classifier();
  auto fr = walker_frames(cfg.cell, static_cast<int>(state.range(0)));
  core::TrackerPipeline pipe(cfg.cell, empty_background(cfg.cell), cfg.pipeline,
                             tracker::tracker_implementations().create(impl, cfg.pipeline.cluster));
  std::vector<double> us, cpu_us;
  long long k = 0;
  double tracks = 0;
  // The thread's CPU time per frame too: on a shared machine the wall-clock
  // p99 is a lost time slice, the CPU p99 is the work.
  const auto cpu_now_us = [] {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return 1e6 * static_cast<double>(ts.tv_sec) + 1e-3 * static_cast<double>(ts.tv_nsec);
  };
  for (auto _ : state) {
    core::Frame& f = fr[k % kLap];
    f.stamp_us = kT0 + k * 40'000;
    const double c0 = cpu_now_us();
    const auto t0 = std::chrono::steady_clock::now();
    const auto& out = pipe.process(f);
    benchmark::DoNotOptimize(out.legs.data());
    us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
    cpu_us.push_back(cpu_now_us() - c0);
    tracks += static_cast<double>(pipe.tracks().size());
    ++k;
  }
  state.counters["tracks_mean"] = k > 0 ? tracks / static_cast<double>(k) : 0.0;
  state.counters["cpu_p50_us"] = core::percentile(cpu_us, 50);
  state.counters["cpu_p99_us"] = core::percentile(cpu_us, 99);
  report(state, us);
}
BENCHMARK_CAPTURE(BM_FrameWalkers, legs, std::string("legs"), false)->Arg(10)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_FrameWalkers, pcl, std::string("pcl"), false)->Arg(10)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_FrameWalkers, legs_classifier, std::string("legs"), true)->Arg(10)->Unit(benchmark::kMicrosecond);

// The leg classifier's cost. The model: SSM_LEG_MODEL (a file from
// tools/ssm_train_legs, e.g. the benchmark's, trained on real scans) or, when
// unset, a forest of the default size trained here on synthetic arcs and
// boards (its trees are shallower than a real model's: less work per cluster).
std::shared_ptr<const core::LegClassifier> bench_classifier() {
  if (const char* path = std::getenv("SSM_LEG_MODEL")) return tracker::load_leg_classifier(path);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> r(0.02, 0.3), range(1.0, 6.0), width(0.05, 0.4), noise(-0.01, 0.01);
  std::vector<core::LegFeatures> legs, others;
  for (int i = 0; i < 2000; ++i) {
    const double radius = r(rng), cx = range(rng), w = width(rng);
    std::vector<core::Point2> arc, board;
    for (int j = 0; j < 9; ++j) {
      const double a = std::numbers::pi * (0.6 + 0.8 * j / 8.0);
      arc.push_back({cx + radius * std::cos(a) + noise(rng), radius * std::sin(a)});
      board.push_back({cx + noise(rng), -w / 2 + w * j / 8.0});
    }
    (radius > 0.05 && radius < 0.09 ? legs : others).push_back(core::leg_features(arc, {0, 0}));
    others.push_back(core::leg_features(board, {0, 0}));
  }
  return std::make_shared<const core::LegClassifier>(core::LegClassifier::train(legs, others));
}

// Features and the forest's vote for one 9-echo cluster.
void BM_LegProbability(benchmark::State& state) {
  const auto c = bench_classifier();
  std::vector<core::Point2> pts;
  for (int j = 0; j < 9; ++j) {
    const double a = std::numbers::pi * (0.6 + 0.8 * j / 8.0);
    pts.push_back({3.0 + 0.06 * std::cos(a), 0.06 * std::sin(a)});
  }
  for (auto _ : state) benchmark::DoNotOptimize(c->leg_probability(core::leg_features(pts, {0, 0})));
  state.counters["trees"] = c->trees();
}
BENCHMARK(BM_LegProbability)->Unit(benchmark::kMicrosecond);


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
        const ssm::laser_scan_t m = tracker::to_scan_msg(core::synth_scan(s, scene, t), s);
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

// A log like a real 52 s NIST trial (34 000 events, 38 MB): every channel at
// the rates and payload sizes the trial logger recorded (ssm_logtool info on
// /tmp/trials/nist_dynamic_1.0_legs/trial.lcm), scans with intensities, 3
// people after the first second, the old TRACKS / OCCLUSION to be replaced.
// Payloads of the other channels are filler: re-tracking copies them unread.
const std::filesystem::path& real_like_log() {
  static const std::filesystem::path file = [] {
    const auto cfg = config();
    auto p = std::filesystem::temp_directory_path() / ("ssm_tracker_bench_real_" + std::to_string(getpid()) + ".lcm");
    std::filesystem::remove(p);
    logger::LogWriter w(p);
    struct Channel {
      const char* name;
      int period_us, bytes;
    };
    const Channel other[] = {{"SSM_STATUS", 5690, 842},   {"ROBOT_STATE", 8000, 172}, {"ROBOT_CIRCLES", 8000, 237},
                             {"GROUND_TRUTH", 10000, 126}, {"HEALTH", 46500, 671},    {"SSM_COMMAND", 50000, 176},
                             {"TRACKS", 40000, 276},       {"OCCLUSION", 40000, 1748}};
    std::vector<uint8_t> filler(2000);
    for (std::size_t i = 0; i < filler.size(); ++i) filler[i] = static_cast<uint8_t>(i * 131 + 7);
    std::vector<uint8_t> b;
    const core::TimeUs end = kT0 + 52'000'000;
    std::vector<core::TimeUs> next;
    for (std::size_t c = 0; c < std::size(other); ++c) next.push_back(kT0 + 1000 + 997 * static_cast<int>(c));
    int k = 0;
    for (core::TimeUs t = kT0; t < end; t += 40'000, ++k) {
      // Both scanners of frame k (the right one 2 ms later), then the other
      // channels up to the next frame, in time order.
      core::SynthScene scene = core::cell_scene(cfg.cell);
      if (k >= 25) {
        const auto pp = people_at(3, k);
        scene.circles.insert(scene.circles.end(), pp.circles.begin(), pp.circles.end());
      }
      std::vector<std::pair<core::TimeUs, int>> order;   // (time, channel: -1-i scanner i, else other)
      for (std::size_t i = 0; i < cfg.cell.scanners.size(); ++i)
        order.emplace_back(t + 1000 + 2000 * static_cast<int>(i), -1 - static_cast<int>(i));
      for (std::size_t c = 0; c < std::size(other); ++c)
        for (; next[c] < t + 40'000; next[c] += other[c].period_us) order.emplace_back(next[c], static_cast<int>(c));
      std::stable_sort(order.begin(), order.end());
      for (const auto& [when, c] : order) {
        if (c >= 0) {
          w.write(other[static_cast<std::size_t>(c)].name, when, filler.data(),
                  static_cast<std::size_t>(other[static_cast<std::size_t>(c)].bytes));
          continue;
        }
        const auto& s = cfg.cell.scanners[static_cast<std::size_t>(-1 - c)];
        ssm::laser_scan_t m = tracker::to_scan_msg(core::synth_scan(s, scene, t), s, k);
        m.nintensities = m.nranges;
        m.intensities.assign(m.ranges_m.size(), 100.0f);
        b.resize(static_cast<std::size_t>(m.getEncodedSize()));
        m.encode(b.data(), 0, static_cast<int>(b.size()));
        w.write("SCAN_" + s.id, when, b.data(), b.size());
      }
    }
    return p;
  }();
  static const struct Remove {
    ~Remove() { std::filesystem::remove(file); }
  } remove_at_exit;
  return file;
}

// Offline re-tracking of the real-like log. Arg: dynamic occlusion every N
// frames (0 = off). Counters: speed_x (log seconds per wall second, best of
// the iterations), the time split of the best run (ms), events and MB of the log.
void BM_RetrackRealLog(benchmark::State& state, const std::string& impl) {
  tools::RetrackOptions o;
  o.config = config();
  o.config.pipeline.occlusion_every_n_frames = static_cast<int>(state.range(0));
  o.impl = impl;
  o.log = real_like_log();
  o.background_frames = 20;
  const auto out =
      std::filesystem::temp_directory_path() / ("ssm_tracker_bench_real_out_" + std::to_string(getpid()) + ".lcm");
  tools::RetrackStats best;
  for (auto _ : state) {
    std::filesystem::remove(out);
    o.out = out;
    const auto s = tools::run_retrack(o);
    if (s.speed_x > best.speed_x) best = s;
  }
  std::filesystem::remove(out);
  state.counters["speed_x"] = best.speed_x;
  state.counters["speed_cpu_x"] = best.speed_cpu_x;
  state.counters["other_ms"] = 1e3 * best.other_s;
  state.counters["decode_ms"] = 1e3 * best.decode_s;
  state.counters["track_ms"] = 1e3 * best.track_s;
  state.counters["write_ms"] = 1e3 * best.write_s;
  state.counters["events"] = static_cast<double>(best.events_in);
  state.counters["MB"] = static_cast<double>(std::filesystem::file_size(o.log)) * 1e-6;
}
BENCHMARK_CAPTURE(BM_RetrackRealLog, legs, std::string("legs"))
    ->Arg(0)->Arg(10)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK_CAPTURE(BM_RetrackRealLog, pcl, std::string("pcl"))
    ->Arg(0)->Arg(10)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(5);

}  // namespace

BENCHMARK_MAIN();
