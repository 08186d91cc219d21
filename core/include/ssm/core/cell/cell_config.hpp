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
//     protected_area: [[x, y], ...]     # optional polygon (>= 3 vertices); default: the
//                                       # square that bounds every scanner's range
//
// In a file, `cell:` is either that mapping or the path of a cell file.
#include <filesystem>
#include <string>
#include <vector>

#include "ssm/core/base/config.hpp"
#include "ssm/core/base/geometry.hpp"
#include "ssm/core/cell/scan_protocol.hpp"

namespace ssm::core::inline cell {

struct ScannerConfig {
  std::string id;
  Pose2 pose;                 // in the robot frame
  double fov_rad = 0.0;
  double resolution_rad = 0.0;
  double rate_hz = 0.0;
  double range_min_m = 0.05;
  double range_max_m = 0.0;
  double noise_m = 0.0;
  int port = 0;
  double latency_s = 0.0;
  double dropout_prob = 0.0;
  ScanProtocol protocol = ScanProtocol::kColaA;  // what the device speaks (the simulator emulates it)

  // Beams are centred on the scanner's x axis: beam 0 at -fov/2.
  int beam_count() const;
  double angle_min_rad() const { return -0.5 * fov_rad; }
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

// Reads a `cell` mapping; every problem goes into r.errors().
CellConfig read_cell(const config::Reader& r);

// Reads the `cell` key of `parent` (mapping, or a path resolved against `file`).
CellConfig read_cell_section(const config::Reader& parent, const std::filesystem::path& file);

// Loads a cell configuration file (top-level `cell:`); throws config::ConfigError.
CellConfig load_cell_file(const std::filesystem::path& file);

}  // namespace ssm::core::cell
