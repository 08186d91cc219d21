// health_beacon: publishes HEALTH at a fixed rate until SIGINT/SIGTERM, so that
// launch tests have a small real process to wait for, kill and respawn.
//   health_beacon --name NAME [--process P] [--rate HZ] [--lcm-url URL] [--start-delay-s S]
//                 [--exit-after-s S] [--exit-code N]
// --process lets a test stand in for a pipeline process (its HEALTH carries that name).
#include <lcm/lcm-cpp.hpp>
#include <spdlog/spdlog.h>

#include <chrono>
#include <thread>

#include <unistd.h>

#include "ssm/common/clock.hpp"
#include "ssm/common/health.hpp"
#include "ssm/common/process.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Publishes HEALTH (process health_beacon, instance NAME) until stopped; a launch-test helper."};
  ssm::common::CommonOptions common;
  ssm::common::add_common_options(app, common);
  std::string name = "beacon", process = "health_beacon";
  int exit_code = 0;
  double rate_hz = 10.0, start_delay_s = 0.0, exit_after_s = 0.0;
  app.add_option("--name", name, "instance name published in HEALTH")->capture_default_str();
  app.add_option("--process", process, "process name published in HEALTH")->capture_default_str();
  app.add_option("--exit-code", exit_code, "exit status when --exit-after-s ends it")->capture_default_str();
  app.add_option("--rate", rate_hz, "HEALTH rate [Hz]")->capture_default_str()->check(CLI::Range(0.1, 100.0));
  app.add_option("--start-delay-s", start_delay_s, "wait this long before the first HEALTH [s]")
      ->capture_default_str();
  app.add_option("--exit-after-s", exit_after_s, "exit by itself after this long, 0 = never [s]")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  ssm::common::setup_logging("health_beacon", common.log_level);
  ssm::common::install_signal_handlers();
  lcm::LCM lcm(ssm::common::resolve_lcm_url(common.lcm_url));
  if (!lcm.good()) {
    spdlog::error("cannot open LCM");
    return 1;
  }
  ssm::common::SystemClock clock;
  ssm::common::HealthReporter health(lcm, process, name, rate_hz);
  const auto t0 = clock.now_utime();
  spdlog::info("health_beacon {} started (pid {})", name, static_cast<long>(getpid()));
  while (!ssm::common::shutdown_requested()) {
    const auto now = clock.now_utime();
    const double up_s = ssm::core::us_to_s(now - t0);
    if (exit_after_s > 0 && up_s >= exit_after_s) {
      spdlog::info("health_beacon {} exiting with {} after {} s", name, exit_code, exit_after_s);
      return exit_code;
    }
    if (up_s >= start_delay_s) {
      health.set("uptime_s", up_s);
      health.maybe_publish(now);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  spdlog::info("health_beacon {} stopping", name);
  return 0;
}
