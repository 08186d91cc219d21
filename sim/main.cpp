// ssm_sim: plays a scenario in real time (docs/DESIGN.md#simulator-and-trial-protocol). See sim/README.md.
#include <lcm/lcm-cpp.hpp>
#include <spdlog/spdlog.h>

#include "sim_app.hpp"
#include "ssm/common/process.hpp"
#include "ssm/common/process_memory.hpp"

int main(int argc, char** argv) {
  CLI::App app{"ssm_sim: simulated SSM cell (SICK CoLa-A scanners, robot controller, GROUND_TRUTH)"};
  ssm::common::CommonOptions common;
  ssm::sim::SimOptions opts;
  std::string scenario_file;
  app.add_option("--scenario", scenario_file, "scenario YAML file (config/scenarios/...)")->required();
  app.add_flag("--empty", opts.empty, "play the cell without humans (to record a background)");
  app.add_option("--bind", opts.bind_address, "address the device servers listen on (0.0.0.0 for multi-host)")
      ->capture_default_str();
  app.add_option("--truth-channel", opts.truth_channel, "ground-truth channel")->capture_default_str();
  app.add_option("--scanner-drift-ppm", opts.scanner_drift_ppm,
                 "scanner device clocks run this much fast (+) or slow (-), ppm")
      ->capture_default_str();
  int send_spin_us = 0;
  app.add_option("--send-spin-us", send_spin_us,
                 "wait the last N us before each telegram by polling the clock, not sleeping: telegrams "
                 "leave on time like a device's (a timer wake-up is 0.1-0.5 ms late on a VM); costs that "
                 "CPU time per telegram")
      ->check(CLI::Range(0, 5000))
      ->capture_default_str();
  ssm::common::add_common_options(app, common);
  CLI11_PARSE(app, argc, argv);
  opts.send_spin_s = send_spin_us * 1e-6;
  ssm::common::setup_logging("ssm_sim", common.log_level);
  ssm::common::prepare_process_memory_logged("ssm_sim");
  ssm::common::install_signal_handlers();

  ssm::core::Scenario scenario;
  try {
    scenario = ssm::core::load_scenario(scenario_file);
  } catch (const ssm::config::ConfigError& e) {
    spdlog::error("invalid scenario:\n{}", e.what());
    return 2;
  }
  lcm::LCM lcm(ssm::common::resolve_lcm_url(common.lcm_url));
  if (!lcm.good()) {
    spdlog::error("cannot open LCM");
    return 1;
  }
  ssm::common::SystemClock clock;
  try {
    ssm::sim::SimApp sim(lcm, clock, std::move(scenario), opts);
    while (!ssm::common::shutdown_requested() && sim.run_once()) {
    }
    spdlog::info("ssm_sim: done after {:.1f} s", sim.elapsed_s());
  } catch (const std::exception& e) {
    spdlog::error("ssm_sim: {}", e.what());
    return 1;
  }
  return 0;
}
