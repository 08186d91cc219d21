// ssm_monitor --config FILE [--mode static|dynamic|directional] [--tracks-channel CH]
// ssm_monitor --print-schema
// Speed and separation monitoring (docs/DESIGN.md#separation-monitoring). See README.md.
#include <spdlog/spdlog.h>

#include <iostream>

#include "ssm/common/process.hpp"
#include "ssm/common/process_memory.hpp"
#include "ssm_monitor/monitor_app.hpp"

int main(int argc, char** argv) {
  CLI::App app{"ssm_monitor: decides STOP / SLOW / RESUME from TRACKS, ROBOT_CIRCLES and OCCLUSION\n"
               "(S = K_H (T_R + T_B) + K_R T_R + B + C per object x robot circle), publishes the\n"
               "HMAC-signed SSM_COMMAND on every change and as a heartbeat, SSM_STATUS and HEALTH.\n"
               "Research tool, not a certified safety device."};
  std::string config_file, mode, tracks_channel;
  app.add_flag_callback(
      "--print-schema",
      [] {
        std::cout << ssm::monitor::monitor_settings_schema();
        throw CLI::Success();
      },
      "print the configuration schema (the table in ssm_monitor/README.md) and exit");
  app.add_option("--config", config_file, "ssm_monitor YAML configuration (schema in ssm_monitor/README.md)")
      ->required();
  app.add_option("--mode", mode, "separation mode, overrides the config's mode")
      ->check(CLI::IsMember(ssm::core::kSeparationModeNames.names()));
  app.add_option("--tracks-channel", tracks_channel,
                 "channel of the tracks to monitor (overrides channels.tracks, default TRACKS)");
  ssm::common::CommonOptions opts;
  ssm::common::add_common_options(app, opts);
  CLI11_PARSE(app, argc, argv);
  ssm::common::setup_logging("ssm_monitor", opts.log_level);
  ssm::common::prepare_process_memory_logged("ssm_monitor");

  ssm::monitor::MonitorSettings settings;
  try {
    settings = ssm::monitor::load_monitor_settings(config_file);
  } catch (const std::exception& e) {
    spdlog::critical("{}", e.what());
    return 2;
  }
  if (!mode.empty()) settings.decision.mode = *ssm::core::parse_mode(mode);
  if (!tracks_channel.empty()) settings.channels.tracks = tracks_channel;

  const std::string url = ssm::common::resolve_lcm_url(opts.lcm_url);
  lcm::LCM lcm(url);
  if (!lcm.good()) {
    spdlog::critical("cannot open LCM (url '{}')", url);
    return 3;
  }
  ssm::common::install_signal_handlers();
  ssm::common::SystemClock clock;
  ssm::monitor::MonitorApp monitor(lcm, clock, std::move(settings));
  while (!ssm::common::shutdown_requested()) monitor.spin_once(100);
  monitor.publish_shutdown_stop();
  spdlog::info("ssm_monitor: shutting down (sent STOP; the bridge also stops when the heartbeat ends)");
  return 0;
}
