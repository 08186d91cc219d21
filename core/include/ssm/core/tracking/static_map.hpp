#pragma once
// A map of the static surroundings learned while tracking (`--background
// online`): an occupancy grid in a fixed frame (the cell's frame on a still
// cell, the odometry frame on a moving base), fed every scan with the echoes
// that are not within reach of a person track (hits) and the free space the
// beams crossed to reach them (ray-traced). The pipeline drops the foreground
// points that fall in occupied cells, so a wall, a chair or a post neither
// starts nor feeds a track once the map knows it (tracker/README.md, "A static
// map learned online", says when a person standing still could be absorbed).
//
// Evidence per cell is log-odds: + hit_log_odds per hit, - free_log_odds per
// beam crossing it, clamped to [min_log_odds, max_log_odds], and decaying
// towards 0 by decay_per_s (a moved chair, odometry drift, a cell out of view
// are forgotten). Occupied: log-odds >= occupied_log_odds. The grid is a
// square window of extent_m around wherever it was last written (a ring
// buffer keyed by the cell's index, so a moving base needs no copying): a cell
// out of the window is unknown (0). Pure: time is an argument.
#include <cstdint>
#include <vector>

#include "ssm/core/base/geometry.hpp"
#include "ssm/core/base/time.hpp"

namespace ssm::core::inline tracking {

struct StaticMapParams {
  double cell_size_m = 0.10;
  double extent_m = 51.2;            // side of the square window kept
  double hit_log_odds = 0.9;
  double free_log_odds = 0.4;
  double occupied_log_odds = 1.5;    // 2 hits on an unknown cell
  double min_log_odds = -2.0;
  double max_log_odds = 3.5;
  double decay_per_s = 0.1;          // |log-odds| lost per second
  double free_margin_m = 0.2;        // a beam clears cells up to this short of its echo
  double max_free_range_m = 10.0;    // a beam clears at most this far (and this far when it had no echo)
  double track_clearance_m = 0.6;    // echoes this close to a person track are not hits
  double person_travel_m = 0.5;      // a track that moved this far over the ground is a person for good
  double query_radius_m = 0.10;      // a point is static when an occupied cell is this close (echo noise)
  // A leg farther than tracks.gate_distance_m from every track starts one
  // only where its cell's log-odds is at most this: 0 lets unknown space
  // (never crossed by a beam) start tracks, a negative value needs free space
  // seen before (no tracks from the edges of what the scanner has seen so far).
  double birth_max_log_odds = 0.0;
  // A cell is occupied only once its evidence has stayed positive this long:
  // a leg planted for a step (or a person's first steps, before their track
  // is a person track) is not static; a post is, after this.
  double min_static_s = 0.5;
};

// One beam of a scan for StaticMap::add_scan: its far end in the fixed frame
// (the echo, or as far as a beam without echo clears) and whether the end is a hit.
struct MapBeam {
  Point2 end;
  bool hit = false;
};

// Every problem of the parameters, as (key, what); empty when usable.
struct ParamProblem {
  const char* key;
  const char* what;
};
std::vector<ParamProblem> static_map_problems(const StaticMapParams& p);

class StaticMap {
 public:
  explicit StaticMap(const StaticMapParams& params);

  // One beam from `origin` (fixed frame) towards `end`: the cells it crosses
  // up to free_margin_m short of `end` (and at most max_free_range_m from the
  // origin) lose evidence; the cell of `end` gains a hit when `hit`.
  void add_ray(Point2 origin, Point2 end, bool hit, TimeUs t_us);
  // The cell of `p` (fixed frame) gains a hit (no free space).
  void add_hit(Point2 p, TimeUs t_us);
  // One scan from `origin`: every cell counts once per scan, a hit if any of
  // the scan's echoes fell in it (even when other beams crossed it: beams
  // grazing an object's edge), else free if any beam crossed it.
  void add_scan(Point2 origin, const std::vector<MapBeam>& beams, TimeUs t_us);

  double log_odds(Point2 p, TimeUs t_us) const;   // 0 where unknown
  // Log-odds >= occupied_log_odds, positive for min_static_s.
  bool occupied(Point2 p, TimeUs t_us) const;
  // An occupied cell whose square overlaps the square of half-side
  // query_radius_m (or radius_m) around p (p's own cell included).
  bool occupied_near(Point2 p, TimeUs t_us) const { return occupied_near(p, t_us, params_.query_radius_m); }
  bool occupied_near(Point2 p, TimeUs t_us, double radius_m) const;
  const StaticMapParams& params() const { return params_; }
  int window_cells() const { return n_; }

 private:
  struct Slot {
    float l = 0.0f;
    std::int32_t kx = INT32_MIN, ky = INT32_MIN;   // the cell held; another = unknown
    TimeUs t_us = 0;                               // when l was last written
    TimeUs positive_since_us = 0;                  // l > 0 without a break since then
    std::uint32_t scan = 0;                        // the add_scan call that last counted it
  };
  Slot& slot(std::int32_t kx, std::int32_t ky);
  const Slot* find(std::int32_t kx, std::int32_t ky) const;
  float decayed(const Slot& s, TimeUs t_us) const;
  void add(std::int32_t kx, std::int32_t ky, double delta, TimeUs t_us);
  // Calls f(kx, ky) for every cell a beam from origin towards end crosses up
  // to free_margin_m short of end (at most max_free_range_m).
  template <class F>
  void trace(Point2 origin, Point2 end, F&& f) const;
  bool static_slot(const Slot& s, TimeUs t_us) const;
  std::uint32_t scan_ = 0;
  std::int32_t index(double v_m) const;

  StaticMapParams params_;
  int n_ = 0;
  std::vector<Slot> slots_;
};

}  // namespace ssm::core::tracking
