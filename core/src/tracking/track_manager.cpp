#include "ssm/core/tracking/track_manager.hpp"

#include <algorithm>
#include <bit>

#include "ssm/core/base/hungarian.hpp"

namespace ssm::core::inline tracking {

bool TrackManager::update(const std::vector<Human>& humans, TimeUs stamp_us) {
  if (started_ && stamp_us <= last_stamp_us_) return false;
  const double dt = started_ ? us_to_s(stamp_us - last_stamp_us_) : 0.0;
  started_ = true;
  last_stamp_us_ = stamp_us;
  const KalmanTuning& kt = params_.kalman;
  for (auto& t : tracks_) t.kf.predict(dt, kt);

  // Cost: squared Mahalanobis distance, gated by it and by plain distance.
  const int rows = static_cast<int>(tracks_.size()), cols = static_cast<int>(humans.size());
  cost_.assign(static_cast<std::size_t>(rows) * cols, 0.0);
  const double forbidden = 1e30;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const double d2 = tracks_[r].kf.mahalanobis2(humans[c].centre, kt);
      const bool ok = d2 <= params_.gate_mahalanobis2 &&
                      distance(tracks_[r].kf.position(), humans[c].centre) <= params_.gate_distance_m;
      cost_[static_cast<std::size_t>(r) * cols + c] = ok ? d2 : forbidden;
    }
  const Assignment a = solve_assignment(cost_, rows, cols, params_.gate_mahalanobis2);

  const std::uint32_t window_mask =
      params_.confirm_window >= 32 ? 0xffffffffu : ((1u << params_.confirm_window) - 1u);
  std::vector<bool> taken(humans.size(), false);
  for (int r = 0; r < rows; ++r) {
    Track& t = tracks_[r];
    t.history = (t.history << 1) & window_mask;
    ++t.frames;
    const int c = a.row_to_col[r];
    if (c >= 0) {
      taken[c] = true;
      const Human& h = humans[c];
      t.kf.update(h.centre, kt);
      t.radius_m = (1.0 - params_.radius_smoothing) * t.radius_m + params_.radius_smoothing * h.radius_m;
      t.leg_count = h.leg_count;
      t.updated_us = stamp_us;
      t.history |= 1u;
      if (t.state == TrackState::coasting) t.state = TrackState::confirmed;
      if (t.state == TrackState::tentative && std::popcount(t.history) >= params_.confirm_hits)
        t.state = TrackState::confirmed;
    } else {
      t.leg_count = 0;
      if (t.state == TrackState::confirmed) t.state = TrackState::coasting;
    }
  }
  // Deletions: coasting past the timeout; tentative ones that cannot reach M of N
  // any more or went unseen too long.
  std::erase_if(tracks_, [&](const Track& t) {
    const double unseen_s = us_to_s(stamp_us - t.updated_us);
    if (t.state == TrackState::tentative) {
      // After N frames the window is full: fewer than M hits means never confirmed.
      const bool window_full = t.frames >= params_.confirm_window &&
                               std::popcount(t.history) < params_.confirm_hits;
      return unseen_s > params_.tentative_timeout_s || window_full;
    }
    return unseen_s > params_.coast_timeout_s;
  });
  for (int c = 0; c < cols; ++c) {
    if (taken[c]) continue;
    Track t;
    t.id = next_id_++;
    t.kf = KalmanCv(humans[c].centre, kt);
    t.radius_m = humans[c].radius_m;
    t.leg_count = humans[c].leg_count;
    t.born_us = t.updated_us = stamp_us;
    t.history = 1u;
    t.frames = 1;
    if (params_.confirm_hits <= 1) t.state = TrackState::confirmed;
    tracks_.push_back(t);
  }
  return true;
}

}  // namespace ssm::core::tracking
