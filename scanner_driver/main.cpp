// scanner_driver: one laser scanner (CoLa-A, CoLa-B or SCIP 2.0) -> laser_scan_t on SCAN_<id>
// (see scanner_driver/README.md).
#include <lcm/lcm-cpp.hpp>
#include <spdlog/spdlog.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "driver_app.hpp"
#include "ssm/common/auth_config.hpp"
#include "ssm/common/process.hpp"
#include "ssm/common/process_memory.hpp"

namespace {

// This process's executable (/proc/self/exe; argv[0] where that is unreadable).
std::filesystem::path executable(const char* argv0) {
  std::error_code ec;
  const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path(argv0) : p;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"scanner_driver: streams scans from one laser scanner (SICK CoLa-A or CoLa-B, Hokuyo SCIP 2.0) over TCP and publishes them as "
               "laser_scan_t on LCM"};
  ssm::common::CommonOptions common;
  ssm::scanner_driver::DriverOptions opts;
  app.add_option("--id", opts.id, "scanner id, exactly as in the cell config (e.g. left)")->required();
  app.add_option("--host", opts.host, "scanner host name or address")->required();
  auto* port_opt = app.add_option("--port", opts.port,
                                  "scanner TCP port (SICK CoLa-A 2111, CoLa-B 2112, Hokuyo UST 10940); default: --device's")
                       ->check(CLI::Range(1, 65535));
  std::string protocol = "cola-a";
  auto* protocol_opt =
      app.add_option("--protocol", protocol,
                     "scanner protocol: " + std::string(ssm::core::kScanProtocolNames.joined("|")) +
                         " (default: --device's, else cola-a)")
          ->check(CLI::IsMember(ssm::core::kScanProtocolNames.names()));
  std::string device;
  app.add_option("--device", device,
                 "device profile: a name (NAME.yaml in --devices-dir, e.g. tim5xx) or a profile's .yaml path; gives "
                 "protocol, port and the scans' range limits");
  std::string devices_dir;
  app.add_option("--devices-dir", devices_dir,
                 "where --device NAME is looked up (default: config/devices, then ../../config/devices from the "
                 "executable's directory)");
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
  if (!device.empty()) {
    try {
      const auto dirs = devices_dir.empty() ? ssm::scanner_driver::default_device_dirs(executable(argv[0]))
                                            : std::vector<std::filesystem::path>{devices_dir};
      const ssm::core::DeviceProfile d = ssm::scanner_driver::find_device(device, dirs);
      if (protocol_opt->count() == 0) protocol = std::string(ssm::core::to_string(d.protocol));
      if (port_opt->count() == 0) opts.port = d.port;
      opts.range_min_m = d.range_min_m;
      opts.range_max_m = d.range_max_m;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s\n", e.what());
      return 2;
    }
  } else if (port_opt->count() == 0) {
    std::fprintf(stderr, "--port is required without --device\n");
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
