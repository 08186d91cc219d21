// Test tool: publishes a deterministic mix of every ssm message type at
// realistic rates (two 1081-beam scanners at 200 Hz, robot at 500 Hz, ...),
// for the logger integration test, the demo and manual checks.
#include <lcm/lcm-cpp.hpp>

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <thread>

#include "message_mix.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Publishes a deterministic mix of ssm messages (test tool)."};
  long count = 10000;
  bool scans_only = false;
  std::string url;
  double time_scale = 1.0;
  bool foreign = false;
  app.add_option("--count", count, "Messages to publish in total")->capture_default_str();
  app.add_flag("--scans-only", scans_only, "Only the two scan streams SCAN_A and SCAN_B (200 Hz each)");
  app.add_option("--time-scale", time_scale, "Publish this many times faster than the nominal rates")
      ->capture_default_str()->check(CLI::PositiveNumber);
  app.add_flag("--foreign", foreign,
               "Then two messages of no ssm type: FOREIGN (16 bytes, fingerprint 0x0123456789abcdef) and "
               "FOREIGN_SHORT (3 bytes, too short for a fingerprint)");
  app.add_option("--lcm-url", url, "LCM URL (default: $LCM_DEFAULT_URL)");
  CLI11_PARSE(app, argc, argv);

  ssm::testing::MessageSchedule schedule(ssm::testing::message_streams(scans_only));
  lcm::LCM lcm(url);
  if (!lcm.good()) {
    std::fprintf(stderr, "cannot open LCM\n");
    return 1;
  }
  const int64_t t0_utime = 1'700'000'000'000'000LL;
  const auto wall0 = std::chrono::steady_clock::now();
  for (long n = 0; n < count; ++n) {
    const auto next = schedule.next();
    std::this_thread::sleep_until(wall0 + std::chrono::duration<double>(next.t_s / time_scale));
    const auto& st = schedule.streams()[next.stream];
    const auto bytes = ssm::testing::make_payload(st, t0_utime + static_cast<int64_t>(next.t_s * 1e6), next.seq);
    if (lcm.publish(st.channel, bytes.data(), static_cast<unsigned>(bytes.size())) != 0) {
      std::fprintf(stderr, "publish on %s failed\n", st.channel);
      return 1;
    }
  }
  if (foreign) {
    const uint8_t unknown[16] = {0x01, 0x23, 0x45, 0x67, 0x89, 0xab, 0xcd, 0xef, 1, 2, 3, 4, 5, 6, 7, 8};
    const uint8_t short_payload[3] = {0xde, 0xad, 0x00};
    if (lcm.publish("FOREIGN", unknown, sizeof unknown) != 0 ||
        lcm.publish("FOREIGN_SHORT", short_payload, sizeof short_payload) != 0) {
      std::fprintf(stderr, "publish of the foreign messages failed\n");
      return 1;
    }
  }
  std::printf("published %ld messages:", count);
  for (std::size_t i = 0; i < schedule.streams().size(); ++i)
    std::printf(" %s=%ld", schedule.streams()[i].channel, schedule.sent()[i]);
  if (foreign) std::printf(" FOREIGN=1 FOREIGN_SHORT=1");
  std::printf("\n");
  return 0;
}
