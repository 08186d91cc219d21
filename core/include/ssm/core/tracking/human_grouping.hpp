#pragma once
// Clusters -> legs -> humans. A leg is a cluster of plausible size; the same
// leg seen by two scanners is merged; two legs within the maximum leg
// separation form one human (closest pairs first), a lone leg is a human
// whose other leg is hidden.
#include <memory>
#include <vector>

#include "ssm/core/tracking/clustering.hpp"
#include "ssm/core/tracking/leg_classifier.hpp"
#include "ssm/core/base/geometry.hpp"

namespace ssm::core::inline tracking {

struct LegParams {
  int min_points = 3;
  double min_width_m = 0.0;     // extent of the cluster's echoes
  double max_width_m = 0.40;    // two legs side by side still pass
  double merge_distance_m = 0.12;   // same leg seen by two scanners
  double max_leg_separation_m = 0.8;   // a walker's legs are up to a step apart
  double leg_radius_m = 0.06;
  double min_radius_m = 0.2;    // smallest body circle published
  // A cluster at least straight_min_width_m wide whose echoes lie closer to
  // one straight line than min_thickness_ratio x its width (RMS, across the
  // line) is a straight edge (a wall's end, a table's side), not a leg: a
  // leg's echoes follow the arc of its front. 0: no shape test (a cell with a
  // recorded background, where only what changed is foreground).
  double min_thickness_ratio = 0.0;
  double straight_min_width_m = 0.1;
  // A trained leg classifier (leg_classifier.hpp), or none: every cluster of
  // plausible size is then a leg (probability 1). With one, a cluster less
  // probable than min_leg_probability is no leg, and the online map never
  // learns the echoes around a leg at least shield_leg_probability probable
  // (static_map.hpp): a person is not absorbed before they have walked. A
  // track with such a leg within track_clearance_m in person_sure_frames
  // frames is a person track (as if it had walked person_travel_m).
  std::shared_ptr<const LegClassifier> classifier;
  double min_leg_probability = 0.0;
  double shield_leg_probability = 1.0;
  int person_sure_frames = 3;
};

// The RMS distance of `points` from their best straight line (total least
// squares: the smaller principal axis); 0 for fewer than 3 points.
double thickness_m(const std::vector<Point2>& points);

struct Leg {
  Point2 centre;
  double width_m = 0.0;
  int points = 0;
  double probability = 1.0;   // the classifier's, 1 without one
};

struct Human {
  Point2 centre;
  double radius_m = 0.0;   // circle enclosing the legs
  int leg_count = 0;
};

// `below_min_probability`, when given, counts the clusters the classifier
// found less probable than min_leg_probability (dropped).
std::vector<Leg> clusters_to_legs(const ForegroundFrame& frame, const Clusters& clusters,
                                  const LegParams& params, int* below_min_probability = nullptr);
// Merges legs closer than merge_distance_m (averaging, weighted by points).
void merge_duplicate_legs(std::vector<Leg>& legs, double merge_distance_m);
std::vector<Human> group_legs(const std::vector<Leg>& legs, const LegParams& params);

}  // namespace ssm::core::tracking
