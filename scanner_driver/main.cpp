// scanner_driver: one laser scanner (CoLa-A, CoLa-B or SCIP 2.0) -> laser_scan_t on SCAN_<id>
// (see scanner_driver/README.md).
#include <lcm/lcm-cpp.hpp>
#include <spdlog/spdlog.h>

#include <string>

#include "driver_app.hpp"
#include "ssm/common/auth_config.hpp"
#include "ssm/common/process.hpp"
#include "ssm/common/process_memory.hpp"

int main(int argc, char** argv) {
  CLI::App app{"scanner_driver: streams scans from one laser scanner (SICK CoLa-A or CoLa-B, Hokuyo SCIP 2.0) over TCP and publishes them as "
               "laser_scan_t on LCM"};
  ssm::common::CommonOptions common;
  ssm::scanner_driver::DriverOptions opts;
  app.add_option("--id", opts.id, "scanner id, exactly as in the cell config (e.g. left)")->required();
  app.add_option("--host", opts.host, "scanner host name or address")->required();
  app.add_option("--port", opts.port, "scanner TCP port (SICK CoLa-A 2111, CoLa-B 2112, Hokuyo UST 10940)")
      ->required()
      ->check(CLI::Range(1, 65535));
  std::string protocol = "cola-a";
  app.add_option("--protocol", protocol, "scanner protocol: " + std::string(ssm::core::kScanProtocolNames.joined("|")))
      ->check(CLI::IsMember(ssm::core::kScanProtocolNames.names()))
      ->capture_default_str();
  app.add_option("--channel", opts.channel, "LCM channel for the scans (default SCAN_<ID>)");
  std::string key_file;
  app.add_option("--key-file", key_file,
                 "key file (64 hex digits, chmod 600) every scan is signed with, e.g. config/keys/demo_cell.key")
      ->required();
  app.add_option("--sender", opts.sender,
                 "sender name in every scan; the tracker accepts one per channel (default scanner_<ID>)");
  ssm::common::add_common_options(app, common);
  CLI11_PARSE(app, argc, argv);
  if (opts.id.empty()) {
    std::fprintf(stderr, "--id: must not be empty\n");
    return 2;
  }
  opts.protocol = *ssm::core::kScanProtocolNames.parse(protocol);
  ssm::common::setup_logging("scanner_driver", common.log_level);
  // Unsigned scans would be rejected by every tracker: refuse to start without a usable key.
  try {
    opts.key = ssm::common::load_key_or_throw(key_file);
  } catch (const std::exception& e) {
    spdlog::critical("--key-file: {} (the driver signs every scan; without the cell's key no tracker accepts them)",
                     e.what());
    return 2;
  }
  ssm::common::prepare_process_memory_logged("scanner_driver");
  ssm::common::install_signal_handlers();

  lcm::LCM lcm(ssm::common::resolve_lcm_url(common.lcm_url));
  if (!lcm.good()) {
    spdlog::error("cannot open LCM");
    return 1;
  }
  ssm::common::SystemClock clock;
  ssm::scanner_driver::DriverApp driver(lcm, clock, opts);
  spdlog::info("scanner '{}': {} on {}:{} -> {} (signed as '{}')", opts.id, protocol, opts.host, opts.port,
               opts.scan_channel(), opts.sender_name());
  while (!ssm::common::shutdown_requested()) driver.run_once();
  driver.stop();
  spdlog::info("scanner '{}': stopped after {} scans, {} malformed telegrams, {} reconnects", opts.id,
               driver.scans_published(), driver.malformed(), driver.reconnects());
  return 0;
}
