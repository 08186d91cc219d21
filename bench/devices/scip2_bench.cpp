// SCIP 2.0 benchmarks for the device layer (speed targets are measured, not
// timed tests; target <= 20 us a scan): the driver's path for one whole
// 1081-step scan block as a UST-10LX sends it - framing, line checksums,
// decoding, the DeviceScan - for MD (distance) and ME (distance +
// intensity), and the codec alone (framer + split + decode, no DeviceScan).
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <string>

#include "ssm/core/devices/scip2.hpp"
#include "ssm/core/devices/scip2_link.hpp"

namespace {

namespace core = ssm::core;

core::EmulatedGeometry ust10lx() {
  core::EmulatedGeometry g;
  g.angle_min_rad = -0.75 * std::numbers::pi;
  g.resolution_rad = std::numbers::pi / 720.0;
  g.beam_count = 1081;
  g.rate_hz = 40.0;
  g.range_min_m = 0.02;
  g.range_max_m = 30.0;
  return g;
}

// Ranges of a room-like scene: 0.5..10 m, some without echo.
core::EmulatedScan scene_scan(std::uint64_t device_us) {
  core::EmulatedScan s;
  s.device_scan_us = device_us;
  s.device_transmission_us = device_us + 18'750;
  for (int i = 0; i < 1081; ++i) {
    const double r = i % 97 == 0 ? 0.0 : 0.5 + 9.5 * std::abs(std::sin(i * 0.013));
    s.ranges_m.push_back(r);
    s.intensities.push_back(r > 0.0 ? 1000.0f + static_cast<float>(i) : 0.0f);
  }
  return s;
}

// A link past its handshake and the scan block its device sends.
struct Streaming {
  std::unique_ptr<core::ScannerLink> link;
  std::string block;
};
Streaming streaming(bool intensities) {
  Streaming s{core::make_scip2_link(intensities), {}};
  auto dev = core::make_scip2_emulator(ust10lx());
  for (const std::string& r : s.link->start()) s.link->feed(dev->on_bytes(r));
  while (auto ev = s.link->next())
    if (const auto* send = std::get_if<core::LinkSend>(&*ev)) s.link->feed(dev->on_bytes(send->bytes));
  while (s.link->next()) {
  }
  s.block = dev->scan_bytes(scene_scan(1'000'000));
  return s;
}

void run_link(benchmark::State& state, bool intensities) {
  Streaming s = streaming(intensities);
  std::size_t beams = 0;
  for (auto _ : state) {
    s.link->feed(s.block);
    auto ev = s.link->next();
    const auto* scan = ev ? std::get_if<core::DeviceScan>(&*ev) : nullptr;
    if (scan == nullptr) {
      state.SkipWithError("no scan decoded");
      break;
    }
    beams = scan->ranges_m.size();
    benchmark::DoNotOptimize(scan->ranges_m.data());
  }
  state.counters["beams"] = static_cast<double>(beams);
  state.counters["block_bytes"] = static_cast<double>(s.block.size());
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * s.block.size()));
}

void BM_Scip2LinkMdScan(benchmark::State& state) { run_link(state, false); }
void BM_Scip2LinkMeScan(benchmark::State& state) { run_link(state, true); }

void BM_Scip2CodecMdScan(benchmark::State& state) {
  const std::string block = streaming(false).block;
  core::scip2::Framer framer;
  core::scip2::ScanData data;
  std::string why;
  for (auto _ : state) {
    framer.feed(block);
    const auto b = framer.next();
    const auto reply = core::scip2::split_reply(b->text, false, why);
    if (!reply || !core::scip2::decode_scan(*reply, data, why)) {
      state.SkipWithError("no scan decoded");
      break;
    }
    benchmark::DoNotOptimize(data.ranges_mm.data());
  }
}

BENCHMARK(BM_Scip2LinkMdScan);
BENCHMARK(BM_Scip2LinkMeScan);
BENCHMARK(BM_Scip2CodecMdScan);

}  // namespace

BENCHMARK_MAIN();
