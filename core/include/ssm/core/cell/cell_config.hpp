#pragma once
// The cell: static objects, scanners and the protected area, in the robot
// frame. One schema shared by cell configurations and scenarios (docs/DESIGN.md#simulator-and-trial-protocol).
//
//   cell:
//     name: nist_testbed                # optional
//     objects:                          # static objects, optional
//       - {type: circle, x: -2.5, y: 0, r: 0.15}
//       - {type: segment, x1: 0, y1: 3, x2: 2, y2: 3}
//     scanners:                         # at least one
//       - {id: left, x: -2.3, y: 0, yaw_deg: 0, fov_deg: 270, resolution_deg: 0.25,
//          rate_hz: 25, range_max_m: 20, noise_m: 0.01, port: 2111,
//          latency_s: 0.2,               # optional, default 0
//          range_min_m: 0.05,            # optional, default 0.05
//          dropout_prob: 0.002,          # optional, default 0 (probability a beam has no echo)
//          protocol: cola-a}             # optional, default cola-a (cola-a|cola-b|scip2)
//       - {id: right, x: 2.3, y: 0, yaw_deg: 180, device: tim5xx, port: 2113}
//     protected_area: [[x, y], ...]     # optional polygon (>= 3 vertices); default: the
//                                       # square that bounds every scanner's range
//
// In a file, `cell:` is either that mapping or the path of a cell file.
//
// The angular range is either `fov_deg` (symmetric about the scanner's x
// axis) or `start_deg` + `end_deg` (frame angles of the first and last beam,
// counter-clockwise from the scanner's x axis: a cropped, asymmetric range,
// e.g. -30 .. 100); resolution_deg must divide it into whole steps. `device: NAME` takes
// protocol, port, range, resolution, rate, range limits, noise and latency
// from a device profile (device_profile.hpp); keys in the entry override the
// profile's (a `fov_deg` in the entry replaces the profile's start/end).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "ssm/core/base/config.hpp"
#include "ssm/core/base/geometry.hpp"
#include "ssm/core/cell/scan_protocol.hpp"

namespace ssm::core::inline cell {

struct ScannerConfig {
  std::string id;
  Pose2 pose;                 // in the robot frame
  double fov_rad = 0.0;       // angular extent, first beam to last
  // Frame angle of beam 0. Unset (a ScannerConfig built in code with only
  // fov_rad): symmetric, -fov/2. read_cell always sets it.
  std::optional<double> start_rad;
  double resolution_rad = 0.0;
  double rate_hz = 0.0;
  double range_min_m = 0.05;
  double range_max_m = 0.0;
  double noise_m = 0.0;
  int port = 0;
  double latency_s = 0.0;
  double dropout_prob = 0.0;
  ScanProtocol protocol = ScanProtocol::kColaA;  // what the device speaks (the simulator emulates it)

  // Beam 0 at angle_min_rad(), the last at angle_min_rad() + fov_rad.
  int beam_count() const;
  double angle_min_rad() const { return start_rad.value_or(-0.5 * fov_rad); }
  double bearing_rad(int beam) const { return angle_min_rad() + beam * resolution_rad; }
};

struct CellConfig {
  std::string name;
  std::vector<Circle> circles;
  std::vector<Segment> segments;
  std::vector<ScannerConfig> scanners;
  Polygon protected_area;

  const ScannerConfig* find_scanner(const std::string& id) const;
};

// Reads a `cell` mapping; every problem goes into r.errors(). `file` is the
// file it came from: `device:` profiles are looked up from there
// (device_profile.hpp); empty: from the current directory.
CellConfig read_cell(const config::Reader& r, const std::filesystem::path& file = {});

// Reads the `cell` key of `parent` (mapping, or a path resolved against `file`).
CellConfig read_cell_section(const config::Reader& parent, const std::filesystem::path& file);

// Loads a cell configuration file (top-level `cell:`); throws config::ConfigError.
CellConfig load_cell_file(const std::filesystem::path& file);

}  // namespace ssm::core::cell
