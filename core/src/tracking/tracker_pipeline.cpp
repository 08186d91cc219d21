#include "ssm/core/tracking/tracker_pipeline.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "ssm/core/base/config.hpp"
#include "ssm/core/tracking/ego_motion.hpp"

namespace ssm::core::inline tracking {

TrackerPipeline::TrackerPipeline(const CellConfig& cell, const Background& background,
                                 const PipelineParams& params, std::unique_ptr<Clusterer> clusterer)
    : cell_(cell), params_(params), clusterer_(std::move(clusterer)), tracks_(params.tracks, params.legs) {
  config::Errors errors;
  for (const auto& m : background_mismatches(background, cell)) errors.add("background", m);
  if (!errors.empty()) throw config::ConfigError("background", std::move(errors));
  std::vector<ScannerView> views;
  for (const auto& s : cell_.scanners) {
    background_.scanners.push_back(*background.find(s.id));
    projectors_.emplace_back(s);
  }
  background_.frames = background.frames;
  background_.none = background.none;
  background_.online = background.online;
  if (background_.online) {
    for (const auto& pr : static_map_problems(params_.static_map)) errors.add(std::string("static_map.") + pr.key, pr.what);
    if (!errors.empty()) throw config::ConfigError("static_map", std::move(errors));
    static_map_.emplace(params_.static_map);
  }
  for (std::size_t i = 0; i < projectors_.size(); ++i)
    views.push_back({&projectors_[i], &background_.scanners[i].ranges_m});
  static_occlusion_ = occluded_regions(views, cell_.protected_area, params_.occlusion);
}

const FrameOutput& TrackerPipeline::process(const Frame& frame, std::optional<Pose2> base_pose) {
  process_tracks(frame, base_pose);
  return process_occlusion(frame);
}

void TrackerPipeline::compensate(std::optional<Pose2> base_pose) {
  if (base_pose && !(std::isfinite(base_pose->x_m) && std::isfinite(base_pose->y_m) && std::isfinite(base_pose->yaw_rad)))
    base_pose.reset();
  if (!base_pose) {
    // Not compensated; the next pose starts over (the motion across the gap is unknown).
    out_.ego_motion = EgoMotion::kNoPose;
    prev_base_.reset();
    return;
  }
  if (prev_base_) {
    tracks_.reexpress(mounted_frame_motion(relative_motion(*prev_base_, *base_pose), params_.cell_on_base));
    out_.ego_motion = EgoMotion::kCompensated;
  } else {
    out_.ego_motion = EgoMotion::kFirstPose;
  }
  prev_base_ = base_pose;
  cell_in_fixed_ = compose(*base_pose, params_.cell_on_base);
}

void TrackerPipeline::predict_tracks(TimeUs stamp_us) {
  predicted_.clear();
  if (!static_map_) return;   // only the online map asks
  for (const Track& t : tracks_.tracks()) {
    const double dt_s = stamp_us > t.checked_us ? us_to_s(stamp_us - t.checked_us) : 0.0;
    const Velocity2 v = t.kf.velocity();
    predicted_.push_back(t.kf.position() + Point2{v.vx_m_s * dt_s, v.vy_m_s * dt_s});
  }
}

void TrackerPipeline::learn_static(const Frame& frame, std::size_t n) {
  const StaticMapParams& mp = params_.static_map;
  // Person tracks: moved person_travel_m over the ground since their birth.
  shield_.clear();
  std::set<int> alive;
  for (const Track& t : tracks_.tracks()) {
    const Point2 p = t.kf.position();
    const Point2 g = transform(cell_in_fixed_, p);
    const auto it = birth_fixed_.try_emplace(t.id, g).first;
    if (distance(it->second, g) >= mp.person_travel_m) persons_.insert(t.id);
    // ... or (with a classifier) found by a leg it is sure of in
    // person_sure_frames frames: one sure frame on a chair leg is not enough.
    for (const Point2& l : shield_legs_)
      if (distance(l, p) <= mp.track_clearance_m) {
        if (++sure_frames_[t.id] >= params_.legs.person_sure_frames) persons_.insert(t.id);
        break;
      }
    if (persons_.count(t.id)) shield_.push_back(p);
    alive.insert(t.id);
  }
  std::erase_if(birth_fixed_, [&](const auto& kv) { return !alive.count(kv.first); });
  std::erase_if(persons_, [&](int id) { return !alive.count(id); });
  std::erase_if(sure_frames_, [&](const auto& kv) { return !alive.count(kv.first); });
  // Legs the classifier is sure of shield their surroundings like a person track.
  shield_.insert(shield_.end(), shield_legs_.begin(), shield_legs_.end());
  const double clear2 = mp.track_clearance_m * mp.track_clearance_m;
  const auto shielded = [&](Point2 p) {
    for (const Point2& c : shield_) {
      const Point2 d = p - c;
      if (dot(d, d) < clear2) return true;
    }
    return false;
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (!frame.scans[i]) continue;
    const ScanProjector& proj = projectors_[i];
    const ScannerConfig& sc = proj.scanner();
    const Point2 origin = transform(cell_in_fixed_, proj.origin());
    const auto& ranges = frame.scans[i]->ranges_m;
    beams_.clear();
    for (int b = 0; b < proj.beam_count(); ++b) {
      const float r = ranges[b];
      if (is_echo(r, sc)) {
        const Point2 p = proj.point(b, r);
        beams_.push_back({transform(cell_in_fixed_, p), !shielded(p)});
      } else if (r == 0.0f || r > sc.range_max_m) {
        // No echo: the beam crossed free space as far as it reaches (clearing
        // only ever keeps more foreground). A return closer than range_min
        // (a blocked or dirty window) clears nothing.
        beams_.push_back({transform(cell_in_fixed_, proj.point(b, mp.max_free_range_m + mp.free_margin_m)), false});
      }
    }
    static_map_->add_scan(origin, beams_, frame.stamp_us);
  }
}

const FrameOutput& TrackerPipeline::process_tracks(const Frame& frame, std::optional<Pose2> base_pose) {
  out_.stamp_us = frame.stamp_us;
  compensate(base_pose);
  fg_.clear();
  const std::size_t n = std::min(frame.scans.size(), projectors_.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (!frame.scans[i]) continue;
    extract_foreground(projectors_[i], background_.scanners[i], frame.scans[i]->ranges_m,
                       params_.background_tolerance_m, params_.legs.leg_radius_m,
                       static_cast<int>(i), fg_);
  }
  // Without a background the static cell is foreground too: only what is
  // inside the protected area can be a person to track. With an online map
  // and a leg classifier, the classifier decides first: the whole scan is
  // clustered; a leg it is sure of is a person's whatever the map holds (and
  // shields the map), any other leg on the map's occupied cells is static;
  // then only the legs inside the area are kept. So a person is neither
  // absorbed where they stand nor learned outside the area before they walk
  // in. Without a classifier, the map's occupied points go before clustering.
  const bool classify_first = background_.none && static_map_ && params_.legs.classifier;
  if (background_.none && !classify_first)
    std::erase_if(fg_.points, [&](const ForegroundPoint& p) { return !contains(cell_.protected_area, p.p); });
  out_.static_points = 0;
  if (static_map_ && !classify_first) {
    const std::size_t before = fg_.points.size();
    std::erase_if(fg_.points, [&](const ForegroundPoint& p) {
      return static_map_->occupied_near(transform(cell_in_fixed_, p.p), frame.stamp_us);
    });
    out_.static_points = static_cast<int>(before - fg_.points.size());
  }
  out_.foreground_points = static_cast<int>(fg_.points.size());
  clusterer_->cluster(fg_, clusters_);
  out_.legs = clusters_to_legs(fg_, clusters_, params_.legs, &out_.legs_below_probability);
  merge_duplicate_legs(out_.legs, params_.legs.merge_distance_m);
  out_.legs_sure = 0;
  if (params_.legs.classifier)
    for (const Leg& l : out_.legs) out_.legs_sure += l.probability >= params_.legs.shield_leg_probability;
  shield_legs_.clear();
  predict_tracks(frame.stamp_us);
  if (classify_first) {
    // A leg that could be a person track's (within leg_gate_m of where it is
    // now) is that person's, not static, however unsure the classifier is of it.
    const auto persons_leg = [&](Point2 p) {
      for (std::size_t i = 0; i < predicted_.size(); ++i)
        if (persons_.count(tracks_.tracks()[i].id) && distance(predicted_[i], p) <= params_.tracks.leg_gate_m) return true;
      return false;
    };
    std::erase_if(out_.legs, [&](const Leg& l) {
      const bool sure = l.probability >= params_.legs.shield_leg_probability;
      if (sure) shield_legs_.push_back(l.centre);
      if (!sure && !persons_leg(l.centre) &&
          static_map_->occupied_near(transform(cell_in_fixed_, l.centre), frame.stamp_us)) {
        out_.static_points += l.points;
        return true;
      }
      return !contains(cell_.protected_area, l.centre);
    });
  }
  if (static_map_) {
    // A leg out of every track's reach would start a track: only where the
    // map allows births (birth_max_log_odds).
    const double reach = params_.tracks.gate_distance_m;
    const auto reached = [&](Point2 p) {
      return std::any_of(predicted_.begin(), predicted_.end(), [&](Point2 c) { return distance(c, p) <= reach; });
    };
    const std::size_t before = out_.legs.size();
    std::erase_if(out_.legs, [&](const Leg& l) {
      return !reached(l.centre) &&
             static_map_->log_odds(transform(cell_in_fixed_, l.centre), frame.stamp_us) >
                 params_.static_map.birth_max_log_odds;
    });
    out_.legs_refused_birth = static_cast<int>(before - out_.legs.size());
  }
  out_.humans = group_legs(out_.legs, params_.legs);
  // A track only the new scans could have seen and did not is missed; one
  // only a held scan could see is missed for the time (that scan measured it
  // in its own frame); one no current scan could see is not missed.
  new_views_.clear();
  held_views_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    if (frame.scans[i]) new_views_.push_back({&projectors_[i], &frame.scans[i]->ranges_m});
    else if (const Scan* held = frame.newest(i)) held_views_.push_back({&projectors_[i], &held->ranges_m});
  }
  tracks_.update(out_.legs, frame.stamp_us, [&](Point2 p) {
    if (any_scan_could_see(new_views_, p, params_.visibility)) return Sight::in_view;
    return any_scan_could_see(held_views_, p, params_.visibility) ? Sight::held : Sight::hidden;
  });
  out_.static_tracks_ended = 0;
  if (static_map_) {
    // A track no leg fed this frame, that never moved like a person, with
    // something static within its radius on the map: the echoes it followed
    // were the surroundings (seen moving while the base turned, or before
    // the map knew them). Coasting on, it would be a false person for
    // hidden_timeout_s.
    const double query_m = params_.static_map.query_radius_m;
    out_.static_tracks_ended = tracks_.end_tracks([&](const Track& t) {
      return t.updated_us != frame.stamp_us && !persons_.count(t.id) &&
             static_map_->occupied_near(transform(cell_in_fixed_, t.kf.position()), frame.stamp_us,
                                        std::max(query_m, t.radius_m));
    });
    learn_static(frame, n);
  }
  out_.occlusion_updated = false;
  return out_;
}

const FrameOutput& TrackerPipeline::process_occlusion(const Frame& frame) {
  const std::size_t n = std::min(frame.scans.size(), projectors_.size());
  if (params_.occlusion_every_n_frames > 0 && frames_ % params_.occlusion_every_n_frames == 0) {
    std::vector<ScannerView> now, bg;
    for (std::size_t i = 0; i < n; ++i) {
      bg.push_back({&projectors_[i], &background_.scanners[i].ranges_m});
      // The newest scan of each scanner: a slower scanner's held one counts.
      if (const Scan* scan = frame.newest(i)) now.push_back({&projectors_[i], &scan->ranges_m});
    }
    out_.dynamic_occlusion = occluded_regions(now, cell_.protected_area, params_.occlusion, &bg);
    out_.occlusion_updated = true;
  }
  ++frames_;
  return out_;
}

}  // namespace ssm::core::tracking
