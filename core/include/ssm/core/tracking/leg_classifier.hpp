#pragma once
// Is a cluster a leg? A random forest (OpenCV's RTrees) over leg_features,
// trained on labelled real scans (tools/ssm_train_legs). The probability is
// the fraction of the trees that vote "leg". Pure: the model comes and goes as
// text (OpenCV's YAML), the process reads and writes the file.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "ssm/core/tracking/leg_features.hpp"

namespace ssm::core::inline tracking {

struct ForestParams {
  int trees = 50;
  int max_depth = 12;
  int min_samples_per_node = 5;
  // The bootstrap samples are drawn from OpenCV's thread's RNG, seeded with
  // this for the training (and restored after): the same data give the same forest.
  std::uint64_t seed = 1;
  // Weigh each class by the inverse of its count: a scan has far more
  // clusters that are no leg, and an unweighted forest learns to say "no".
  bool balance_classes = true;
};

class LegClassifier {
 public:
  // Trains on examples of legs and of everything else. Throws
  // std::invalid_argument when either set is empty or a feature is not finite.
  static LegClassifier train(const std::vector<LegFeatures>& legs, const std::vector<LegFeatures>& others,
                             const ForestParams& params = {});
  // Throws std::invalid_argument (with OpenCV's reason) when the text is no
  // trained forest of kLegFeatureCount features.
  static LegClassifier from_text(const std::string& model_yaml);
  std::string to_text() const;

  // In [0, 1]; 0 for features that are not finite.
  double leg_probability(const LegFeatures& f) const;
  int trees() const;

 private:
  struct Impl;
  explicit LegClassifier(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}
  std::shared_ptr<const Impl> impl_;   // immutable after training or loading: copies share it
};

}  // namespace ssm::core::tracking
