#pragma once
// What the monitor decides on, as core value types (converted from LCM in
// ssm_monitor/lcm_convert.cpp). A missing input (nothing received yet) is a
// null pointer in MonitorInputs.
#include <Eigen/Core>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "ssm/core/base/geometry.hpp"
#include "ssm/core/base/time.hpp"

namespace ssm::core::inline safety {

enum class TrackerStatus : std::int8_t { kOk = 0, kDegraded = 1, kFault = 2 };  // = track_list_t.STATUS_*

struct TrackInput {
  std::int32_t id = 0;
  Point2 position;
  Velocity2 velocity;
  double radius_m = 0.0;
  Eigen::Matrix4d covariance = Eigen::Matrix4d::Zero();  // (x, y, vx, vy), SI
};

struct TracksInput {
  TimeUs utime = 0;
  TrackerStatus status = TrackerStatus::kOk;
  std::string status_text;
  std::vector<TrackInput> tracks;
};

struct RobotCircleInput {
  std::string name;
  Point2 position;
  Velocity2 velocity;
  double radius_m = 0.0;
};

struct RobotInput {
  TimeUs utime = 0;
  double commanded_speed_m_s = 0.0;  // programmed TCP speed: the speed the robot resumes to
  std::vector<RobotCircleInput> circles;
};

struct OccludedRegion {
  bool dynamic = false;  // polygon_t.KIND_DYNAMIC
  Polygon polygon;
};

struct OcclusionInput {
  TimeUs utime = 0;
  std::vector<OccludedRegion> regions;
};

struct MonitorInputs {
  const TracksInput* tracks = nullptr;
  const RobotInput* robot = nullptr;
  const OcclusionInput* occlusion = nullptr;
  // Faults of the inputs' channels found by the process: rogue traffic (rejected
  // messages within the hold time) or a sender's clock too far ahead, each a
  // reason naming the channel. Any one is a STOP (a person may be hidden
  // behind a forgery; a fast clock makes old data look fresh).
  std::span<const std::string> channel_faults{};
};

}  // namespace ssm::core::safety
