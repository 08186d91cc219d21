#pragma once
// Tracks of people from their legs (tracker/README.md, "Person tracks").
// Each frame: every track's constant-velocity Kalman filter is predicted to
// the frame's stamp; the frame's legs are assigned to tracks, at most two per
// track (Hungarian on the leg's distance to the predicted centre, normalised
// by the leg spread and the track's position uncertainty, gated; then a track
// with one leg takes a free leg within a step of it as its second); a track's
// legs give one measurement of its centre: across the walking direction the
// mean of two legs, or of the seen leg and the remembered position of the
// hidden one, or the lone leg itself with a larger variance; along it, while
// a leg stands in a walking gait, where the body passes over the standing
// foot (gait.hpp), else the same mean. Legs nobody took start tracks (a pair, or a
// lone leg far from every track), never within a person's reach of a track.
// Life cycle by time, not by frame counts (frames come per scan at mixed
// rates): tentative -> confirmed (confirm_hits measurements over at least
// confirm_s) -> coasting (missed where a scan could see it, or unmeasured for
// coast_after_s) -> deleted (missed for coast_timeout_s while visible, or
// unmeasured for hidden_timeout_s). A frame that could not see a track (the
// caller's visibility test) does not count as a miss.
#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "ssm/core/base/time.hpp"
#include "ssm/core/tracking/gait.hpp"
#include "ssm/core/tracking/human_grouping.hpp"
#include "ssm/core/tracking/kalman_cv.hpp"

namespace ssm::core::inline tracking {

enum class TrackState : std::int8_t { tentative = 0, confirmed = 1, coasting = 2 };

struct TrackParams {
  KalmanTuning kalman;                    // meas_var_m2: a centre from two legs
  double one_leg_meas_var_m2 = 0.01;      // one leg + the other's remembered position ((10 cm)^2)
  double lone_leg_meas_var_m2 = 0.04;     // one leg, the other unknown: the leg itself ((20 cm)^2)
  double leg_memory_s = 0.5;              // a hidden leg's position is remembered this long
  double both_legs_width_m = 0.16;        // a leg cluster at least this wide is both legs together
  double leg_spread_m = 0.2;              // typical leg distance from the person's centre (cost scale)
  double leg_gate_m = 0.55;               // a leg within this of the predicted centre ...
  double gate_sigmas = 3.0;               // ... plus this many position sigmas may be the person's
  double gate_distance_m = 1.0;           // and never farther
  double step_reach_m = 1.2;              // a track's second leg: within this of its first
  double birth_exclusion_m = 0.4;         // no track starts from a leg pair this close to a track
  double lone_birth_exclusion_m = 1.2;    // nor from a lone leg this close (legs up to a step apart)
  int confirm_hits = 3;                   // measurements ...
  double confirm_s = 0.08;                // ... over at least this long confirm a track (3 scans at 25 Hz)
  double coast_after_s = 0.2;             // unmeasured this long (even where hidden): coasting
  double coast_timeout_s = 1.0;           // missed this long where visible: deleted
  double hidden_timeout_s = 2.0;          // unmeasured this long, visible or not: deleted
  double tentative_timeout_s = 0.2;       // a tentative track missed (or unmeasured 2x) this long: deleted
  double radius_smoothing = 0.3;          // weight of a new radius measurement
  GaitParams gait;                        // standing and swinging legs, the centre from a standing foot
};

struct Track {
  int id = 0;
  TrackState state = TrackState::tentative;
  KalmanCv kf;
  double radius_m = 0.0;
  int leg_count = 0;          // legs in the last measurement, 0 when coasting
  TimeUs born_us = 0;
  TimeUs updated_us = 0;      // last measurement
  int hits = 0;               // measurements since birth
  double missed_s = 0.0;      // time missed where visible since the last measurement
  TimeUs checked_us = 0;      // last frame that measured the track or looked for it
  // The two legs' last positions and when each was seen (0: never).
  std::array<Point2, 2> legs{};
  std::array<TimeUs, 2> leg_seen_us{};
  GaitState gait;             // which leg stands since when, how long a stance lasts
};

// Could the frame's scans have seen a person at this place? in_view: a new
// scan of the frame could (a miss); held: only a scanner's current scan that
// an earlier frame already used could (time passes as missed, but this frame
// brought no evidence); hidden: none could (not a miss).
enum class Sight : std::int8_t { hidden, held, in_view };
using VisibilityTest = std::function<Sight(Point2)>;

class TrackManager {
 public:
  // `legs`: the leg geometry (max_leg_separation_m pairs legs that start a
  // track, leg_radius_m and min_radius_m size the body circle).
  explicit TrackManager(const TrackParams& params, const LegParams& legs = {})
      : params_(params), leg_params_(legs) {}

  // One frame at stamp_us with its legs. Stamps must not decrease (an older
  // one is ignored and returns false; an equal one is a second frame of the
  // same instant). `visible` unset: every track is in view.
  bool update(const std::vector<Leg>& legs, TimeUs stamp_us, const VisibilityTest& visible = {});
  const std::vector<Track>& tracks() const { return tracks_; }
  const TrackParams& params() const { return params_; }

  // The frame the tracks are expressed in moved (a scanner on a moving base):
  // `motion` is the new frame in the old one (ego_motion.hpp,
  // relative_motion). Every track's state and remembered legs are
  // re-expressed in the new frame; velocities stay over the ground. Call it
  // before the next update, at that frame's stamp.
  void reexpress(const Pose2& motion);

  // Ends every track `ended` says (the caller knows better than the track's
  // own life cycle: e.g. a static map that now explains its place). Returns
  // how many ended.
  int end_tracks(const std::function<bool(const Track&)>& ended);

 private:
  void measure(Track& t, const Leg* a, const Leg* b, TimeUs stamp_us);
  void observe(Track& t, int k, Point2 at, TimeUs stamp_us) const;
  void miss(Track& t, TimeUs stamp_us, const VisibilityTest& visible) const;
  void births(const std::vector<Leg>& legs, const std::vector<bool>& taken, TimeUs stamp_us);
  void birth(Point2 centre, double var_m2, double radius_m, int leg_count, Point2 leg_a, Point2 leg_b,
             bool both_known, TimeUs stamp_us);

  TrackParams params_;
  LegParams leg_params_;
  std::vector<Track> tracks_;
  int next_id_ = 1;
  TimeUs last_stamp_us_ = 0;
  bool started_ = false;
  std::vector<double> cost_;
};

}  // namespace ssm::core::tracking
