// CoLa-A benchmarks for the device layer (speed targets are measured, not
// timed tests): parse + decode of one 1081-beam telegram as the simulator
// sends it (DIST1 + RSSI1), the streaming path the driver runs (ScanStream fed
// one telegram per read), and the simulator's cost of making one telegram
// (ray cast + noise + format) in the reference cell with a standing mannequin.
#include <benchmark/benchmark.h>

#include <string>

#include "scanner_server.hpp"
#include "ssm/core/devices/cola_a.hpp"
#include "ssm/core/devices/cola_a_link.hpp"
#include "ssm/core/devices/cola_stream.hpp"
#include "ssm/core/sim/human_motion.hpp"
#include "ssm/core/sim/scenario.hpp"

namespace {

namespace cola = ssm::core::cola;

ssm::core::Scenario scenario() {
  return ssm::core::load_scenario(std::string(SSM_SOURCE_DIR) + "/config/scenarios/test_standing.yaml");
}

ssm::core::Scene scene_of(const ssm::core::Scenario& s, double t_s) {
  ssm::core::Scene scene{s.cell.circles, s.cell.segments};
  for (const auto& h : s.humans) {
    const auto st = ssm::core::human_state_at(h, t_s);
    scene.circles.push_back(st.legs[0]);
    scene.circles.push_back(st.legs[1]);
  }
  return scene;
}

// One telegram exactly as ssm_sim's left scanner sends it.
std::string sim_telegram() {
  const auto s = scenario();
  auto cfg = s.cell.scanners.at(0);
  cfg.port = 0;  // any free port: the server is only used to make telegrams
  ssm::sim::ScannerServer server(cfg, "127.0.0.1", 1, 0.0, 0.0);
  auto emulator = ssm::core::make_cola_a_emulator(server.geometry());
  emulator->on_bytes(cola::frame("sEN LMDscandata 1"));
  return emulator->scan_bytes(server.measure(1.0, scene_of(s, 1.0)));
}

void BM_ParseDecode1081(benchmark::State& state) {
  const std::string framed = sim_telegram();
  const std::string_view body(framed.data() + 1, framed.size() - 2);
  for (auto _ : state) {
    auto parsed = cola::parse_telegram(body);
    auto decoded = cola::decode_scan(std::get<cola::ScanTelegram>(parsed));
    benchmark::DoNotOptimize(decoded);
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * framed.size()));
  state.counters["telegram_bytes"] = static_cast<double>(framed.size());
}
BENCHMARK(BM_ParseDecode1081)->Unit(benchmark::kMicrosecond);

void BM_StreamFeed1081(benchmark::State& state) {
  const std::string framed = sim_telegram();
  cola::ScanStream stream;
  for (auto _ : state) {
    stream.feed(framed);
    while (auto ev = stream.next()) benchmark::DoNotOptimize(*ev);
  }
  if (stream.counters().scans != static_cast<std::uint64_t>(state.iterations())) state.SkipWithError("lost scans");
}
BENCHMARK(BM_StreamFeed1081)->Unit(benchmark::kMicrosecond);

void BM_SimMakeTelegram1081(benchmark::State& state) {
  const auto s = scenario();
  auto cfg = s.cell.scanners.at(0);
  cfg.port = 0;
  ssm::sim::ScannerServer server(cfg, "127.0.0.1", 1, 0.0, 0.0);
  const auto scene = scene_of(s, 1.0);
  auto emulator = ssm::core::make_cola_a_emulator(server.geometry());
  emulator->on_bytes(cola::frame("sEN LMDscandata 1"));
  for (auto _ : state) benchmark::DoNotOptimize(emulator->scan_bytes(server.measure(1.0, scene)));
}
BENCHMARK(BM_SimMakeTelegram1081)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
