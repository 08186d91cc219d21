// Sign and verify one 1081-beam laser_scan_t (8.7 kB encoded), as the scanner
// driver and the tracker do for every scan (target <= 10 us each).
//   BM_SignScan:    fill the trailer, LCM-encode once, HMAC-SHA256 over the bytes, write the tag
//   BM_VerifyScan:  HMAC-SHA256 over the received bytes (tag taken as zero), constant-time compare
//   BM_VerifyScanTwoKeys: a key changeover, the message signed with the second key (worst case)
//   BM_EncodeScan:  the LCM encoding alone, for comparison (a publisher pays it anyway)
// Run: build/bin/bench_message_auth
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "ssm/common/signed_channel.hpp"
#include "ssm/laser_scan_t.hpp"
#include "ssm/track_list_t.hpp"

namespace {

ssm::laser_scan_t scan_1081() {
  ssm::laser_scan_t s{};
  s.utime = 1'700'000'000'000'000;
  s.scanner_id = "left";
  s.angle_min_rad = -135.0 * M_PI / 180.0;
  s.angle_increment_rad = 0.25 * M_PI / 180.0;
  s.range_max_m = 20.0;
  s.scan_time_s = 0.04;
  s.nranges = 1081;
  s.ranges_m.resize(1081);
  for (int i = 0; i < 1081; ++i) s.ranges_m[static_cast<std::size_t>(i)] = 2.0f + 0.001f * static_cast<float>(i);
  return s;
}

ssm::core::AuthKey key(std::uint8_t seed) {
  ssm::core::AuthKey k{};
  for (std::size_t i = 0; i < k.size(); ++i) k[i] = static_cast<std::uint8_t>(seed + 7 * i);
  return k;
}

void BM_EncodeScan(benchmark::State& state) {
  ssm::laser_scan_t s = scan_1081();
  std::vector<std::uint8_t> buf(static_cast<std::size_t>(s.getEncodedSize()));
  for (auto _ : state) {
    s.encode(buf.data(), 0, static_cast<int>(buf.size()));
    benchmark::DoNotOptimize(buf.data());
  }
  state.counters["bytes"] = static_cast<double>(buf.size());
}
BENCHMARK(BM_EncodeScan);

void BM_SignScan(benchmark::State& state) {
  ssm::laser_scan_t s = scan_1081();
  ssm::common::MessageSigner signer("scanner_left", key(1), 1);
  std::int64_t now = s.utime;
  for (auto _ : state) {
    signer.sign(s, ++now);
    benchmark::DoNotOptimize(signer.bytes().data());
  }
  state.counters["bytes"] = static_cast<double>(signer.bytes().size());
}
BENCHMARK(BM_SignScan);

void verify(benchmark::State& state, int keys_configured) {
  ssm::laser_scan_t s = scan_1081();
  const ssm::core::AuthKey signing = key(2);
  ssm::common::MessageSigner signer("scanner_left", signing, 1);
  signer.sign(s, s.utime);
  const std::vector<std::uint8_t> bytes = signer.bytes();
  std::vector<ssm::core::AuthKey> raw;
  if (keys_configured == 2) raw.push_back(key(9));  // the old key first: the worst case
  raw.push_back(signing);
  std::vector<ssm::core::MacKey> keys = ssm::core::prepare_keys(raw);  // as common::SignedInput holds them
  for (auto _ : state) {
    const auto r = ssm::common::check_bytes(bytes.data(), bytes.size(), keys);
    if (r != ssm::core::TagCheck::kValid) state.SkipWithError("tag did not verify");
    benchmark::DoNotOptimize(r);
  }
}
void BM_VerifyScan(benchmark::State& state) { verify(state, 1); }
void BM_VerifyScanTwoKeys(benchmark::State& state) { verify(state, 2); }
BENCHMARK(BM_VerifyScan);
BENCHMARK(BM_VerifyScanTwoKeys);

// A key prepared per message (the first version): algorithm look-up,
// allocation and key setup each time, for comparison.
void BM_VerifyScanUnprepared(benchmark::State& state) {
  ssm::laser_scan_t s = scan_1081();
  ssm::common::MessageSigner signer("scanner_left", key(2), 1);
  signer.sign(s, s.utime);
  const std::vector<std::uint8_t> bytes = signer.bytes();
  const std::vector<ssm::core::AuthKey> keys{key(2)};
  for (auto _ : state) benchmark::DoNotOptimize(ssm::common::check_bytes(bytes.data(), bytes.size(), keys));
}
BENCHMARK(BM_VerifyScanUnprepared);

// A small message (an empty TRACKS list): what the per-message overhead is.
void BM_VerifyEmptyTracks(benchmark::State& state, bool prepared) {
  ssm::track_list_t t{};
  t.utime = 1'700'000'000'000'000;
  t.tracker_name = "legs";
  ssm::common::MessageSigner signer("tracker", key(3), 1);
  signer.sign(t, t.utime);
  const std::vector<std::uint8_t> bytes = signer.bytes();
  const std::vector<ssm::core::AuthKey> raw{key(3)};
  std::vector<ssm::core::MacKey> macs = ssm::core::prepare_keys(raw);
  for (auto _ : state) {
    const auto r = prepared ? ssm::common::check_bytes(bytes.data(), bytes.size(), macs)
                            : ssm::common::check_bytes(bytes.data(), bytes.size(), raw);
    benchmark::DoNotOptimize(r);
  }
  state.counters["bytes"] = static_cast<double>(bytes.size());
}
BENCHMARK_CAPTURE(BM_VerifyEmptyTracks, prepared, true);
BENCHMARK_CAPTURE(BM_VerifyEmptyTracks, unprepared, false);

}  // namespace

BENCHMARK_MAIN();
