// Logger benchmarks (see logger/README.md for the numbers on this machine):
//   Recorder/*   events through LCM (memq://) -> handler -> bounded queue ->
//                writer thread -> file, until every event is on disk; fails
//                (SkipWithError) if a single event was dropped.
//   LogWriter/*  the writer alone (lcm::LogFile), for comparison.
//   IndexBuild   LogReader on a log of SSM_BENCH_LOG_MB (default 256) MB of the
//                nominal message mix: mmap + time index, warm page cache.
//   Seek*        time -> event via the index; selecting a 1 s window.
//   Dump/*       ssm_logtool dump's JSON per event.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <memory>
#include <random>
#include <thread>

#include "message_mix.hpp"
#include "ssm/common/clock.hpp"
#include "ssm/logger/lcm_types.hpp"
#include "ssm/logger/log_reader.hpp"
#include "ssm/logger/log_select.hpp"
#include "ssm/logger/log_tools.hpp"
#include "ssm/logger/log_writer.hpp"
#include "ssm/logger/recorder.hpp"

namespace {

using namespace ssm;
namespace fs = std::filesystem;

constexpr int64_t kT0 = 1'700'000'000'000'000LL;

struct Payload {
  std::string channel;
  int64_t utime;
  std::vector<uint8_t> data;
};

// `n` events of the nominal mix (or scans only).
std::vector<Payload> make_events(std::size_t n, bool scans_only) {
  testing::MessageSchedule s(testing::message_streams(scans_only));
  std::vector<Payload> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto next = s.next();
    const auto& st = s.streams()[next.stream];
    const int64_t t = kT0 + static_cast<int64_t>(next.t_s * 1e6);
    out.push_back({st.channel, t, testing::make_payload(st, t, next.seq)});
  }
  return out;
}

// Recorder end to end. Each iteration publishes a batch (handler enqueues as
// LCM dispatches) then waits until the writer thread has written all of it.
void BM_Recorder(benchmark::State& state, bool scans_only) {
  const auto events = make_events(static_cast<std::size_t>(state.range(0)), scans_only);
  testing::TempDir dir;
  lcm::LCM lcm("memq://");
  common::SystemClock clock;
  logger::RecorderOptions opts;
  opts.output = dir / "bench.lcm";
  opts.exclude = "HEALTH";
  logger::Recorder rec(lcm, clock, opts);
  uint64_t bytes = 0, expected = 0;
  for (auto _ : state) {
    for (const auto& e : events) {
      lcm.publish(e.channel, e.data.data(), static_cast<unsigned>(e.data.size()));
      lcm.handleTimeout(0);
      bytes += e.data.size();
    }
    expected += events.size();
    while (rec.stats().written + rec.stats().dropped < expected) std::this_thread::yield();
  }
  rec.stop();
  const auto s = rec.stats();
  if (s.dropped > 0) state.SkipWithError(("dropped " + std::to_string(s.dropped)).c_str());
  state.SetItemsProcessed(static_cast<int64_t>(s.written));
  state.SetBytesProcessed(static_cast<int64_t>(bytes));
  state.counters["queue_high_water"] = static_cast<double>(s.queue_high_water);
  state.counters["dropped"] = static_cast<double>(s.dropped);
}
BENCHMARK_CAPTURE(BM_Recorder, scans_1081, true)->Arg(2000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_Recorder, mix, false)->Arg(10000)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_LogWriter(benchmark::State& state, bool scans_only) {
  const auto events = make_events(static_cast<std::size_t>(state.range(0)), scans_only);
  testing::TempDir dir;
  logger::LogWriter w(dir / "bench.lcm");
  uint64_t bytes = 0;
  for (auto _ : state) {
    for (const auto& e : events) {
      w.write(e.channel, e.utime, e.data.data(), e.data.size());
      bytes += e.data.size();
    }
    w.flush();
  }
  state.SetItemsProcessed(static_cast<int64_t>(w.events()));
  state.SetBytesProcessed(static_cast<int64_t>(bytes));
}
BENCHMARK_CAPTURE(BM_LogWriter, scans_1081, true)->Arg(2000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LogWriter, mix, false)->Arg(10000)->Unit(benchmark::kMillisecond);

// One big log of the nominal mix, written once for the read-side benchmarks.
struct BigLog {
  testing::TempDir dir;
  fs::path path;
  uint64_t bytes = 0, events = 0;
  BigLog() {
    const char* env = std::getenv("SSM_BENCH_LOG_MB");
    const uint64_t target = static_cast<uint64_t>(env ? std::atof(env) : 256.0) * 1000000ULL;
    path = dir / "big.lcm";
    testing::MessageSchedule s(testing::message_streams(false));
    logger::LogWriter w(path);
    // Reuse one payload per stream: content does not matter to the index.
    std::vector<std::vector<uint8_t>> payloads;
    for (const auto& st : s.streams()) payloads.push_back(testing::make_payload(st, kT0, 0));
    while (w.bytes() < target) {
      const auto next = s.next();
      const auto& p = payloads[next.stream];
      w.write(s.streams()[next.stream].channel, kT0 + static_cast<int64_t>(next.t_s * 1e6), p.data(), p.size());
    }
    w.flush();
    bytes = fs::file_size(path);
    events = w.events();
  }
};
const BigLog& big_log() {
  static const BigLog log;
  return log;
}

void BM_IndexBuild(benchmark::State& state) {
  const BigLog& log = big_log();
  { const logger::LogReader warm(log.path); }  // page cache
  for (auto _ : state) {
    const logger::LogReader r(log.path);
    benchmark::DoNotOptimize(r.size());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * log.bytes));
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * log.events));
  state.counters["log_MB"] = static_cast<double>(log.bytes) / 1e6;
  state.counters["events"] = static_cast<double>(log.events);
}
BENCHMARK(BM_IndexBuild)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_SeekByTime(benchmark::State& state) {
  const logger::LogReader r(big_log().path);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> at(0, r.duration_s());
  for (auto _ : state) benchmark::DoNotOptimize(r.lower_bound(r.utime_at(at(rng))));
  state.counters["events"] = static_cast<double>(r.size());
}
BENCHMARK(BM_SeekByTime);

void BM_SelectOneSecond(benchmark::State& state) {
  const logger::LogReader r(big_log().path);
  const logger::ChannelFilter filter("SCAN_.*|TRACKS");
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> at(0, r.duration_s() - 1);
  for (auto _ : state) {
    const double s = at(rng);
    benchmark::DoNotOptimize(logger::select_events(r, s, s + 1, filter));
  }
}
BENCHMARK(BM_SelectOneSecond)->Unit(benchmark::kMicrosecond);

void BM_Dump(benchmark::State& state, bool scans_only) {
  const auto events = make_events(2000, scans_only);
  testing::TempDir dir;
  {
    logger::LogWriter w(dir / "dump.lcm");
    for (const auto& e : events) w.write(e.channel, e.utime, e.data.data(), e.data.size());
  }
  const logger::LogReader r(dir / "dump.lcm");
  const auto& types = logger::builtin_types();
  uint64_t n = 0, bytes = 0, json_bytes = 0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < r.size(); ++i) {
      const auto ev = r.event(i);
      const std::string line = logger::dump_event_json(types, ev);
      json_bytes += line.size();
      bytes += ev.size;
      ++n;
    }
  }
  state.SetItemsProcessed(static_cast<int64_t>(n));
  state.SetBytesProcessed(static_cast<int64_t>(bytes));
  state.counters["json_bytes_per_event"] = static_cast<double>(json_bytes) / static_cast<double>(n);
}
BENCHMARK_CAPTURE(BM_Dump, scans_1081, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Dump, mix, false)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
