#pragma once
// Keeps the latest message of each kind and turns them into a Scene: the one
// place the viewer converts LCM messages (scans with the cell's scanner poses).
#include <map>
#include <optional>
#include <string>

#include "scene.hpp"
#include "ssm/ground_truth_t.hpp"
#include "ssm/laser_scan_t.hpp"
#include "ssm/occlusion_map_t.hpp"
#include "ssm/robot_circles_t.hpp"
#include "ssm/ssm_status_t.hpp"
#include "ssm/track_list_t.hpp"

namespace ssm::tools {

struct ViewerChannels {
  std::string scan_prefix = "SCAN_";
  std::string tracks = "TRACKS";
  std::string occlusion = "OCCLUSION";
  std::string circles = "ROBOT_CIRCLES";
  std::string status = "SSM_STATUS";
  std::string truth = "GROUND_TRUTH";
};

class SceneBuilder {
 public:
  // Data older than stale_s at the scene's time is not drawn.
  explicit SceneBuilder(core::CellConfig cell, double stale_s = 1.0);

  void on_scan(const ssm::laser_scan_t& m);
  void on_tracks(const ssm::track_list_t& m) { tracks_ = m; }
  void on_occlusion(const ssm::occlusion_map_t& m) { occlusion_ = m; }
  void on_circles(const ssm::robot_circles_t& m) { circles_ = m; }
  void on_status(const ssm::ssm_status_t& m) { status_ = m; }
  void on_truth(const ssm::ground_truth_t& m) { truth_ = m; }

  // Decodes and dispatches by channel; false when the payload did not decode.
  bool on_message(const std::string& channel, const void* data, int size);

  std::int64_t unknown_scanners() const { return unknown_scanners_; }
  Scene scene(core::TimeUs now_us, core::TimeUs start_us) const;

  ViewerChannels channels;

 private:
  bool fresh(core::TimeUs t, core::TimeUs now) const;
  core::CellConfig cell_;
  core::DurationUs stale_us_;
  std::map<std::string, std::pair<core::TimeUs, ScanPoints>> scans_;
  std::optional<ssm::track_list_t> tracks_;
  std::optional<ssm::occlusion_map_t> occlusion_;
  std::optional<ssm::robot_circles_t> circles_;
  std::optional<ssm::ssm_status_t> status_;
  std::optional<ssm::ground_truth_t> truth_;
  std::int64_t unknown_scanners_ = 0;
};

// Radius of the 2-sigma circle of a 2x2 position covariance (largest eigenvalue).
double two_sigma_radius_m(double cxx, double cxy, double cyy);

}  // namespace ssm::tools
