#pragma once
// The samples of ssm_train_legs: clusters of the LaserScans of a ROS 1 bag,
// labelled leg (positive bags, by the leg_cluster_positions annotations) or
// not (negative bags: every cluster), as leg_features; and the confusion of a
// trained classifier on them. Files are read here, nothing is written.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "segment.hpp"
#include "ssm/core/tracking/leg_classifier.hpp"
#include "ssm/core/tracking/leg_features.hpp"

namespace ssm::tools::train_legs {

// What makes a run unusable (bad bag, absent topic, no samples): the message
// names the bag and the topic.
class TrainError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct BagTopic {
  std::filesystem::path bag;
  std::string topic;   // sensor_msgs/LaserScan
  std::string name() const { return bag.string() + " " + topic; }
};

struct CollectParams {
  SegmentParams segment;
  std::string positions_topic = "/leg_cluster_positions";   // geometry_msgs/PoseArray, laser frame
  double match_m = 0.05;           // cluster centroid to annotated position
  int undersample_negative = 10;   // keep every n-th negative cluster
};

struct Sample {
  core::LegFeatures features;
  long long scan = 0;   // index of the scan on its topic
  int first_beam = 0;
};

struct BagSamples {
  BagTopic source;
  bool positive = false;
  std::vector<Sample> samples;
  long long scans = 0;            // LaserScans on the topic
  long long scans_used = 0;       // positive bags: with a non-empty annotation before them
  long long clusters = 0;         // kept by the segmentation in the scans used
  long long position_arrays = 0;  // PoseArrays on the positions topic
  long long positions = 0;        // poses in those arrays at the scans used
  long long positions_matched = 0;  // of those, with a kept cluster within match_m (the rest: split or
                                    // dropped otherwise than when they were annotated)
};

// Reads the bag; throws TrainError (a BagError's or decode error's text, the
// topic absent or of another type, no sample).
BagSamples collect_samples(const BagTopic& source, bool positive, const CollectParams& p);

// The samples' features of the positive (or the negative) bags among `bags`.
std::vector<core::LegFeatures> features_of(const std::vector<BagSamples>& bags, bool positive);

struct Confusion {
  long long legs = 0, legs_kept = 0;          // legs with p >= threshold
  long long others = 0, others_rejected = 0;  // others with p < threshold
  double legs_kept_fraction() const { return legs ? double(legs_kept) / double(legs) : 0.0; }
  double others_rejected_fraction() const { return others ? double(others_rejected) / double(others) : 0.0; }
};

inline constexpr double kLegThreshold = 0.5;

Confusion confusion(const core::LegClassifier& c, const std::vector<BagSamples>& bags);

}  // namespace ssm::tools::train_legs
