#pragma once
// A scanner model's defaults (config/devices/NAME.yaml): what it speaks, on
// which port, its angular range, resolution, rate and range limits. A cell's
// scanner entry names one with `device: NAME` (cell_config.hpp) and
// scanner_driver --device NAME picks protocol and port from it.
//
//   device:
//     protocol: cola-b        # cola-a|cola-b|scip2
//     port: 2112              # TCP port
//     start_deg: -135         # frame angle of the first beam (CCW from the scanner's x axis)
//     end_deg: 135            # frame angle of the last beam
//     resolution_deg: 0.3333333333333333   # divides end - start into whole steps
//     rate_hz: 15
//     range_min_m: 0.05
//     range_max_m: 25
//     noise_m: 0.02           # optional: typical 1-sigma range noise
//     latency_s: 0.0          # optional: typical output latency
//
// Where a name is found: `devices/NAME.yaml` or `config/devices/NAME.yaml`
// in the directory of the file that names it, then in each parent directory
// up to the root (so config/cells/*.yaml, config/scenarios/*.yaml and a test's
// temporary directory all find theirs); a value ending in .yaml is a path
// relative to that file (config::resolve_path).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "ssm/core/base/config.hpp"
#include "ssm/core/cell/scan_protocol.hpp"

namespace ssm::core::inline cell {

struct DeviceProfile {
  std::string name;  // file stem, e.g. "tim5xx"
  ScanProtocol protocol = ScanProtocol::kColaA;
  int port = 0;
  double start_deg = 0.0;
  double end_deg = 0.0;
  double resolution_deg = 0.0;
  double rate_hz = 0.0;
  double range_min_m = 0.0;
  double range_max_m = 0.0;
  std::optional<double> noise_m;
  std::optional<double> latency_s;
};

// Reads a `device` mapping; every problem goes into r.errors().
DeviceProfile read_device_profile(const config::Reader& r, std::string name);

// Loads a profile file (top-level `device:`); throws config::ConfigError.
DeviceProfile load_device_profile(const std::filesystem::path& file);

// The files a `device:` value names, most specific first (see above); a
// value ending in .yaml is the one path it names.
std::vector<std::filesystem::path> device_profile_candidates(const std::filesystem::path& referring_file,
                                                             const std::string& value);

// The first candidate that exists; nothing when none does.
std::optional<std::filesystem::path> find_device_profile(const std::filesystem::path& referring_file,
                                                         const std::string& value);

// The keys profiles and scanner entries share, read and checked alike.
struct AngularRange {
  double start_deg = 0.0;  // frame angle of the first beam
  double end_deg = 0.0;    // of the last
  double resolution_deg = 0.0;
};
// Exactly one of `fov_deg` (symmetric: -fov/2 .. fov/2) or `start_deg` +
// `end_deg`; `resolution_deg` must divide the range into whole steps.
AngularRange read_angular_range(const config::Reader& r);
// `protocol` (a name of kScanProtocolNames), `fallback` when absent.
ScanProtocol read_scan_protocol(const config::Reader& r, ScanProtocol fallback);
// `port`, a TCP port.
int read_port(const config::Reader& r);

// The profile names (NAME.yaml stems) in `dir`, sorted; empty when it is no directory.
std::vector<std::string> device_profile_names(const std::filesystem::path& dir);

}  // namespace ssm::core::cell
