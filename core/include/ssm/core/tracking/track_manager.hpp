#pragma once
// Tracks of humans: gated globally optimal association (Hungarian on the
// squared Mahalanobis distance), a constant-velocity Kalman filter per track,
// and the life cycle tentative -> confirmed (M hits in the last N frames)
// -> coasting (no measurement) -> deleted (coast timeout).
#include <cstdint>
#include <vector>

#include "ssm/core/tracking/human_grouping.hpp"
#include "ssm/core/tracking/kalman_cv.hpp"
#include "ssm/core/base/time.hpp"

namespace ssm::core::inline tracking {

enum class TrackState : std::int8_t { tentative = 0, confirmed = 1, coasting = 2 };

struct TrackParams {
  KalmanTuning kalman;
  double gate_mahalanobis2 = 13.8;   // chi-square 2 dof, 99.9 %
  double gate_distance_m = 1.0;      // and never farther than this
  int confirm_hits = 3;              // M ...
  int confirm_window = 5;            // ... of the last N frames
  double coast_timeout_s = 1.0;      // confirmed track deleted after this without a measurement
  double tentative_timeout_s = 0.2;  // tentative track deleted after this without a measurement
  double radius_smoothing = 0.3;     // weight of a new radius measurement
};

struct Track {
  int id = 0;
  TrackState state = TrackState::tentative;
  KalmanCv kf;
  double radius_m = 0.0;
  int leg_count = 0;          // legs in this frame's measurement, 0 when coasting
  TimeUs born_us = 0;
  TimeUs updated_us = 0;      // last measurement
  std::uint32_t history = 0;  // bit 0 = this frame had a measurement
  int frames = 0;             // frames since birth, including it
};

class TrackManager {
 public:
  explicit TrackManager(const TrackParams& params) : params_(params) {}

  // One frame at stamp_us (must increase; an older stamp is ignored and returns false).
  bool update(const std::vector<Human>& humans, TimeUs stamp_us);
  const std::vector<Track>& tracks() const { return tracks_; }
  const TrackParams& params() const { return params_; }

 private:
  TrackParams params_;
  std::vector<Track> tracks_;
  int next_id_ = 1;
  TimeUs last_stamp_us_ = 0;
  bool started_ = false;
  std::vector<double> cost_;
};

}  // namespace ssm::core::tracking
