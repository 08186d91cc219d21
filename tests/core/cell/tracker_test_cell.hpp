#pragma once
// Shared by the tracker's core tests: the NIST reference cell, its empty-cell
// background by ray casting, and frames of synthetic scans.
#include <string>

#include "ssm/core/tracking/background.hpp"
#include "ssm/core/cell/cell_config.hpp"
#include "ssm/core/tracking/frame_assembler.hpp"
#include "ssm/core/sim/scan_synth.hpp"

namespace ssm::test {

inline core::CellConfig nist_cell() {
  return core::load_cell_file(std::string(SSM_SOURCE_DIR) + "/config/cells/nist_testbed.yaml");
}

inline core::Background empty_background(const core::CellConfig& cell) {
  core::BackgroundRecorder rec(cell);
  for (const auto& s : cell.scanners) rec.add(core::synth_scan(s, core::cell_scene(cell), 0));
  return rec.result();
}

// One frame: every scanner in `cell` ray-cast at the same stamp.
inline core::Frame synth_frame(const core::CellConfig& cell, const core::SynthScene& people,
                               core::TimeUs stamp_us) {
  core::SynthScene scene = core::cell_scene(cell);
  scene.circles.insert(scene.circles.end(), people.circles.begin(), people.circles.end());
  core::Frame f;
  for (const auto& s : cell.scanners) f.scans.emplace_back(core::synth_scan(s, scene, stamp_us));
  f.stamp_us = stamp_us;
  return f;
}

}  // namespace ssm::test
