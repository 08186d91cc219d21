#pragma once
// A small ray caster for tests and benchmarks: the exact range of every beam
// of a scanner to the nearest circle or segment (0 = no echo within range).
// Humans are modelled as two leg circles.
#include <vector>

#include "ssm/core/cell/cell_config.hpp"
#include "ssm/core/base/geometry.hpp"
#include "ssm/core/cell/scan.hpp"
#include "ssm/core/sim/scan_raycast.hpp"

namespace ssm::core::inline sim {

// The simulator's scene type: the same ray caster serves sim and tests.
using SynthScene = Scene;

std::vector<float> synth_ranges(const ScannerConfig& scanner, const SynthScene& scene);
Scan synth_scan(const ScannerConfig& scanner, const SynthScene& scene, TimeUs stamp_us);

// The cell's static objects as a scene.
SynthScene cell_scene(const CellConfig& cell);
// Two legs of radius leg_r_m, centred `half_sep_m` either side of `centre`
// across the walking direction `heading_rad`.
void add_person(SynthScene& scene, Point2 centre, double heading_rad, double half_sep_m = 0.1,
                double leg_r_m = 0.06);

}  // namespace ssm::core::sim
