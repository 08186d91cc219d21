#pragma once
// Shared by the tracker process tests: the NIST cell and config, an empty-cell
// background by ray casting, and synthetic laser_scan_t messages.
#include <unistd.h>

#include <lcm/lcm-cpp.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>

#include "lcm_convert.hpp"
#include "ssm/core/tracking/background.hpp"
#include "ssm/common/auth_config.hpp"
#include "ssm/core/base/config.hpp"
#include "ssm/common/signed_channel.hpp"
#include "ssm/core/sim/scan_synth.hpp"
#include "tracker_config.hpp"

namespace ssm::test {

// A fresh directory under the temp dir for one test (per process, so parallel runs don't collide).
inline std::filesystem::path scratch_dir(const std::string& prefix, const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path d = fs::temp_directory_path() / (prefix + "_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

inline std::string source(const std::string& rel) { return std::string(SSM_SOURCE_DIR) + "/" + rel; }

// The text of the shipped config/tracker/nist.yaml with its ../ paths made
// absolute, so an edited copy works from a scratch directory.
inline std::string nist_yaml_text() {
  std::ifstream in(source("config/tracker/nist.yaml"));
  std::string nist((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (std::size_t at; (at = nist.find("../")) != std::string::npos;) nist.replace(at, 3, source("config") + "/");
  return nist;
}

// The problems load_tracker_config lists for `file` (its ConfigError's text),
// empty when it loads.
inline std::string config_problems(const std::filesystem::path& file) {
  try {
    tracker::load_tracker_config(file);
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return {};
}

inline tracker::TrackerConfig nist_config() {
  return tracker::load_tracker_config(source("config/tracker/nist.yaml"));
}

// The cell's demo key (config/keys/demo_cell.key), which nist.yaml names.
inline core::AuthKey demo_key() { return common::load_key_or_throw(source("config/keys/demo_cell.key")); }

// The scanner drivers of the cell: one signer per scanner, as scanner_<id> with the demo key.
struct ScanSigners {
  explicit ScanSigners(const core::CellConfig& cell, core::TimeUs first_seq = 1000) {
    for (const auto& s : cell.scanners) signers.emplace(s.id, common::MessageSigner("scanner_" + s.id, demo_key(), first_seq));
  }
  // Signs `m` as scanner `id` (sent_utime = sent_utime) and publishes it on SCAN_<id>.
  void publish(lcm::LCM& lcm, const std::string& id, ssm::laser_scan_t m, core::TimeUs sent_utime) {
    signers.at(id).publish(lcm, "SCAN_" + id, m, sent_utime);
  }
  std::map<std::string, common::MessageSigner> signers;
};

inline core::Background empty_background(const core::CellConfig& cell) {
  core::BackgroundRecorder rec(cell);
  for (const auto& s : cell.scanners) rec.add(core::synth_scan(s, core::cell_scene(cell), 0));
  return rec.result();
}

// The scan message scanner `s` sends of the cell plus `people` at stamp_us.
inline ssm::laser_scan_t scan_msg(const core::CellConfig& cell, const core::ScannerConfig& s,
                                  const core::SynthScene& people, core::TimeUs stamp_us, int seq = 0) {
  core::SynthScene scene = core::cell_scene(cell);
  scene.circles.insert(scene.circles.end(), people.circles.begin(), people.circles.end());
  return tracker::to_scan_msg(core::synth_scan(s, scene, stamp_us), s, seq);
}

inline core::SynthScene one_person(core::Point2 p) {
  core::SynthScene s;
  core::add_person(s, p, 0.0);
  return s;
}

}  // namespace ssm::test
