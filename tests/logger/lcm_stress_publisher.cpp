// Test tool: publishes a deterministic mix of every ssm message type at
// realistic rates (two 1081-beam scanners at 200 Hz, robot at 500 Hz, ...),
// for the logger integration test, the demo and manual checks.
#include <lcm/lcm-cpp.hpp>

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <thread>
#include <vector>

#include "test_messages.hpp"

namespace {

struct Stream {
  const char* channel;
  double rate_hz;
  int kind;  // which message to make
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Publishes a deterministic mix of ssm messages (test tool)."};
  long count = 10000;
  bool scans_only = false;
  std::string url;
  double time_scale = 1.0;
  app.add_option("--count", count, "Messages to publish in total")->capture_default_str();
  app.add_flag("--scans-only", scans_only, "Only the two scan streams SCAN_A and SCAN_B (200 Hz each)");
  app.add_option("--time-scale", time_scale, "Publish this many times faster than the nominal rates")
      ->capture_default_str();
  app.add_option("--lcm-url", url, "LCM URL (default: $LCM_DEFAULT_URL)");
  CLI11_PARSE(app, argc, argv);

  std::vector<Stream> streams = {{"SCAN_A", 200, 0}, {"SCAN_B", 200, 0}};
  if (!scans_only) {
    const std::vector<Stream> more = {{"TRACKS", 200, 1},        {"OCCLUSION", 50, 2},   {"ROBOT_STATE", 500, 3},
                                      {"ROBOT_CIRCLES", 500, 4}, {"SSM_COMMAND", 20, 5}, {"SSM_STATUS", 200, 6},
                                      {"GROUND_TRUTH", 100, 7},  {"HEALTH_SIM", 10, 8}};
    streams.insert(streams.end(), more.begin(), more.end());
  }
  lcm::LCM lcm(url);
  if (!lcm.good()) {
    std::fprintf(stderr, "cannot open LCM\n");
    return 1;
  }
  std::vector<long> sent(streams.size(), 0);
  const int64_t t0_utime = 1'700'000'000'000'000LL;
  const auto wall0 = std::chrono::steady_clock::now();
  for (long n = 0; n < count; ++n) {
    // Next message: the stream whose next sample time is earliest.
    std::size_t k = 0;
    double best = 1e300;
    for (std::size_t i = 0; i < streams.size(); ++i) {
      const double t = static_cast<double>(sent[i]) / streams[i].rate_hz;
      if (t < best) { best = t; k = i; }
    }
    std::this_thread::sleep_until(wall0 + std::chrono::duration<double>(best / time_scale));
    const int64_t utime = t0_utime + static_cast<int64_t>(best * 1e6);
    const int32_t seq = static_cast<int32_t>(sent[k]);
    const char* ch = streams[k].channel;
    switch (streams[k].kind) {
      case 0: { auto m = ssm::testing::make_scan(utime, seq, ch + 5); lcm.publish(ch, &m); break; }
      case 1: { auto m = ssm::testing::make_track_list(utime, seq); lcm.publish(ch, &m); break; }
      case 2: { auto m = ssm::testing::make_occlusion(utime); lcm.publish(ch, &m); break; }
      case 3: { auto m = ssm::testing::make_robot_state(utime, seq); lcm.publish(ch, &m); break; }
      case 4: { auto m = ssm::testing::make_robot_circles(utime); lcm.publish(ch, &m); break; }
      case 5: { auto m = ssm::testing::make_command(utime, seq); lcm.publish(ch, &m); break; }
      case 6: { auto m = ssm::testing::make_status(utime); lcm.publish(ch, &m); break; }
      case 7: { auto m = ssm::testing::make_ground_truth(utime); lcm.publish(ch, &m); break; }
      default: { auto m = ssm::testing::make_health(utime); lcm.publish(ch, &m); break; }
    }
    ++sent[k];
  }
  std::printf("published %ld messages:", count);
  for (std::size_t i = 0; i < streams.size(); ++i) std::printf(" %s=%ld", streams[i].channel, sent[i]);
  std::printf("\n");
  return 0;
}
