#pragma once
// One tracker frame end to end, shared by every implementation: checked scans
// -> foreground points -> (implementation's clusters) -> legs -> tracks
// (FrameOutput::humans: the frame's legs grouped, for diagnostics; tracks take
// the legs themselves, track_manager.hpp), and occlusion polygons (static once from the background, dynamic
// every k-th frame). Pure: the frame carries its time.
//
// A scanner on a moving base: a frame may come with the base's pose in a
// fixed frame (odometry). The pipeline then re-expresses the tracks by the
// cell frame's motion since the previous frame with a pose (the cell frame is
// mounted on the base at cell_on_base) before they are predicted, so they move
// over the ground; tracks stay expressed (and published) in the cell frame. A
// frame without a pose is not compensated (FrameOutput::ego_motion says which).
// With `--background online` the static map (static_map.hpp) lives in the
// fixed frame: the odometry's with poses, the cell's without.
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "ssm/core/tracking/background.hpp"
#include "ssm/core/cell/cell_config.hpp"
#include "ssm/core/tracking/clustering.hpp"
#include "ssm/core/tracking/frame_assembler.hpp"
#include "ssm/core/tracking/human_grouping.hpp"
#include "ssm/core/tracking/occlusion.hpp"
#include "ssm/core/tracking/static_map.hpp"
#include "ssm/core/cell/scan_points.hpp"
#include "ssm/core/tracking/track_manager.hpp"
#include "ssm/core/tracking/visibility.hpp"

namespace ssm::core::inline tracking {

struct PipelineParams {
  double background_tolerance_m = 0.10;
  ClusterParams cluster;
  LegParams legs;
  TrackParams tracks;
  VisibilityParams visibility;        // which tracks a frame's scans could have seen
  OcclusionParams occlusion;
  int occlusion_every_n_frames = 1;   // 0 = no dynamic occlusion
  StaticMapParams static_map;         // used with an online background
  Pose2 cell_on_base;                 // the cell frame's pose on a moving base (ego-motion)
};

// How a frame's base motion was handled.
enum class EgoMotion : std::int8_t {
  kNoPose,        // the frame came without the base's pose: not compensated
  kFirstPose,     // the first pose (or the first after frames without): nothing to compensate yet
  kCompensated,   // the tracks were carried across the motion since the previous frame
};

struct FrameOutput {
  TimeUs stamp_us = 0;
  int foreground_points = 0;
  int static_points = 0;              // foreground dropped in the static map's occupied cells
  int legs_refused_birth = 0;         // legs out of every track's reach where the map allows no birth
  int static_tracks_ended = 0;        // unmeasured non-person tracks where the map now holds the static
  int legs_below_probability = 0;     // with a leg classifier: clusters less probable than min_leg_probability
  int legs_sure = 0;                  // ... and legs at least shield_leg_probability probable
  EgoMotion ego_motion = EgoMotion::kNoPose;
  std::vector<Leg> legs;
  std::vector<Human> humans;
  bool occlusion_updated = false;     // dynamic polygons computed this frame
  std::vector<Polygon> dynamic_occlusion;
};

class TrackerPipeline {
 public:
  // Throws config::ConfigError when the background does not match the cell.
  TrackerPipeline(const CellConfig& cell, const Background& background,
                  const PipelineParams& params, std::unique_ptr<Clusterer> clusterer);

  // Frame scans are indexed like cell.scanners and already checked.
  // process = process_tracks + process_occlusion on the same frame. The split
  // lets a live tracker publish the tracks (the latency-critical output)
  // before it spends time on the frame's dynamic occlusion.
  // `base_pose`: the base's pose in the fixed frame at the frame's stamp, when known.
  const FrameOutput& process(const Frame& frame, std::optional<Pose2> base_pose = std::nullopt);
  const FrameOutput& process_tracks(const Frame& frame, std::optional<Pose2> base_pose = std::nullopt);
  // Dynamic occlusion of the frame last given to process_tracks (when due);
  // `frame` must be that frame.
  const FrameOutput& process_occlusion(const Frame& frame);

  const std::vector<Track>& tracks() const { return tracks_.tracks(); }
  const std::vector<Polygon>& static_occlusion() const { return static_occlusion_; }
  const CellConfig& cell() const { return cell_; }
  // The learned static map (online background only, else null) and the cell
  // frame's pose in its fixed frame at the last frame.
  const StaticMap* static_map() const { return static_map_ ? &*static_map_ : nullptr; }
  const Pose2& cell_in_fixed() const { return cell_in_fixed_; }
  // Tracks that have moved person_travel_m over the ground, or (with a leg
  // classifier) were fed by a leg it is sure of: their echoes never feed the
  // static map, by id.
  const std::set<int>& person_ids() const { return persons_; }
  std::string name() const { return clusterer_->name(); }

 private:
  CellConfig cell_;
  Background background_;   // ordered like cell_.scanners
  PipelineParams params_;
  std::unique_ptr<Clusterer> clusterer_;
  std::vector<ScanProjector> projectors_;
  TrackManager tracks_;
  std::vector<Polygon> static_occlusion_;
  ForegroundFrame fg_;
  Clusters clusters_;
  std::vector<ScannerView> new_views_, held_views_;   // the frame's new and held scans
  FrameOutput out_;
  long long frames_ = 0;
  // Ego-motion and the static map.
  void compensate(std::optional<Pose2> base_pose);
  void learn_static(const Frame& frame, std::size_t n);
  void predict_tracks(TimeUs stamp_us);   // predicted_: each track at the stamp (online map only)
  std::vector<Point2> predicted_;
  std::map<int, int> sure_frames_;     // frames each track was near a leg the classifier is sure of
  std::optional<StaticMap> static_map_;
  std::optional<Pose2> prev_base_;      // the base's pose at the previous frame with one
  Pose2 cell_in_fixed_;
  std::map<int, Point2> birth_fixed_;   // each track's first position over the ground
  std::set<int> persons_;
  std::vector<Point2> shield_;          // person tracks' positions this frame (cell frame)
  std::vector<Point2> shield_legs_;     // legs the classifier is sure of this frame, in the area or not
  std::vector<MapBeam> beams_;
};

}  // namespace ssm::core::tracking
