// CoLa-B benchmarks (speed targets are measured, not timed tests): parse +
// decode of one binary scan with RSSI as the emulator sends it, a TiM571
// (811 beams, 270 deg at 1/3 deg) and a 1081-beam LMS1xx; and the driver's
// whole path for the 811-beam scan (ScannerLink: framer, checksum, parse,
// decode). Target <= 20 us each for parse + decode.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <string>

#include "ssm/core/devices/cola_b.hpp"
#include "ssm/core/devices/cola_b_link.hpp"

namespace {

namespace core = ssm::core;
constexpr double kDeg = std::numbers::pi / 180.0;

// One framed scan of `beams` over 270 deg: ranges 0.5 .. ~20 m and some
// beams without an echo, intensities 0 .. 999.
std::string scan_frame(int beams) {
  const core::EmulatedGeometry g{-135.0 * kDeg, 270.0 * kDeg / (beams - 1), beams, 15.0, 0.05, 25.0, 0x1234567u};
  auto emu = core::make_cola_b_emulator(g);
  emu->on_bytes(core::colab::frame(core::colab::scandata_request(true)));
  core::EmulatedScan s;
  s.counter = 7;
  s.device_scan_us = 123456789;
  s.device_transmission_us = s.device_scan_us + 1500;
  for (int i = 0; i < beams; ++i) {
    s.ranges_m.push_back(i % 37 == 0 ? 0.0 : 0.5 + std::fmod(i * 0.0731, 19.5));
    s.intensities.push_back(static_cast<float>(i % 1000));
  }
  return emu->scan_bytes(s);
}

void parse_decode(benchmark::State& state, int beams) {
  const std::string framed = scan_frame(beams);
  const std::string_view payload(framed.data() + core::colab::kHeaderBytes, framed.size() - core::colab::kHeaderBytes - 1);
  for (auto _ : state) {
    auto parsed = core::colab::parse_payload(payload);
    auto decoded = core::cola::decode_scan(std::get<core::cola::ScanTelegram>(parsed));
    benchmark::DoNotOptimize(decoded);
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * framed.size()));
  state.counters["frame_bytes"] = static_cast<double>(framed.size());
}

void BM_ColaBParseDecode811(benchmark::State& state) { parse_decode(state, 811); }
BENCHMARK(BM_ColaBParseDecode811)->Unit(benchmark::kMicrosecond);

void BM_ColaBParseDecode1081(benchmark::State& state) { parse_decode(state, 1081); }
BENCHMARK(BM_ColaBParseDecode1081)->Unit(benchmark::kMicrosecond);

void BM_ColaBLinkFeed811(benchmark::State& state) {
  const std::string framed = scan_frame(811);
  auto link = core::make_cola_b_link();
  for (auto _ : state) {
    link->feed(framed);
    while (auto ev = link->next()) benchmark::DoNotOptimize(*ev);
  }
  if (link->counters().scans != static_cast<std::uint64_t>(state.iterations())) state.SkipWithError("lost scans");
}
BENCHMARK(BM_ColaBLinkFeed811)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
