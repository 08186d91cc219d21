#pragma once
// What the viewer shows at one instant, as plain data in the robot frame. The
// renderer draws a Scene; SceneBuilder fills one from LCM messages.
#include <optional>
#include <string>
#include <vector>

#include "ssm/core/cell/cell_config.hpp"
#include "ssm/core/base/geometry.hpp"
#include "ssm/core/base/time.hpp"

namespace ssm::tools {

struct ScanPoints {
  std::string scanner_id;
  int colour_index = 0;               // index of the scanner in the cell config
  std::vector<core::Point2> points;   // robot frame
};

struct HumanView {
  int id = 0;
  core::Point2 centre;
  core::Velocity2 velocity;
  double radius_m = 0.0;        // inner circle: the body
  double uncertainty_radius_m = 0.0;    // dashed: body + 2-sigma position uncertainty
  std::optional<double> separation_m;   // outer circle: S of this human's closest pair (D is
                                        // centre to centre: a robot centre inside it -> stop)
  bool coasting = false;
};

struct RobotCircleView {
  std::string name;
  core::Point2 centre;
  double radius_m = 0.0;                  // inner circle: the robot part
  std::optional<double> separation_m;     // outer circle: S of this circle's closest pair
                                          // (a human centre inside it -> stop)
};

struct OcclusionView {
  bool dynamic = false;                   // static (background) or dynamic (this frame)
  core::Polygon polygon;
};

enum class Lamp { unknown, run, slow, stop };

struct TruthHumanView {
  int id = 0;
  core::Point2 centre;
};

struct Scene {
  core::TimeUs utime = 0;
  double t_s = 0.0;                       // since the start of the log (or of the viewer)
  std::vector<core::Circle> static_circles;    // background objects from the cell
  std::vector<core::Segment> static_segments;
  core::Polygon protected_area;
  std::vector<core::Pose2> scanner_poses;
  std::vector<ScanPoints> scans;
  std::vector<HumanView> humans;
  std::vector<RobotCircleView> robot;
  std::vector<OcclusionView> occlusions;
  std::vector<TruthHumanView> truth_humans;
  std::optional<core::Point2> truth_tcp;
  Lamp lamp = Lamp::unknown;
  std::string mode;                       // static / dynamic / directional
  std::string reason;
  std::optional<double> speed_limit_m_s;
  std::optional<double> min_margin_m;     // min D - S
  std::optional<double> decisive_distance_m, decisive_separation_m;
  std::string decisive_label;             // e.g. "human 3 - tool"
  std::optional<double> truth_min_distance_m;
  std::optional<double> tcp_speed_m_s;
  std::string tracker_status;
};

// The static part of a scene from a cell configuration.
Scene scene_from_cell(const core::CellConfig& cell);

}  // namespace ssm::tools
