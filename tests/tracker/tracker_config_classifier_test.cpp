// The tracker configuration's `pipeline.legs.classifier:` section (a trained
// leg classifier, core/tracking/leg_classifier.hpp; tracker/README.md "A leg
// classifier").
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "ssm/core/base/config.hpp"
#include "ssm/core/tracking/leg_classifier.hpp"
#include "tracker_config.hpp"
#include "tracker_test_util.hpp"

namespace {

using namespace ssm;

// The shipped nist.yaml with absolute paths and `section` added to its legs.
std::string nist_with_classifier(const std::string& section) {
  std::string nist = test::nist_yaml_text();
  const std::string end = "straight_min_width_m: 0.1}";
  const std::size_t at = nist.find(end);
  EXPECT_NE(at, std::string::npos);
  nist.insert(at + end.size() - 1, ",\n         classifier: " + section);
  return nist;
}

// Made-up feature vectors, every feature the same value: any feature a tree
// tries splits them.
core::LegFeatures with_radius(float r) { return core::LegFeatures::Constant(r); }

// A two-tree forest from them: a loadable model.
std::string tiny_model() {
  const std::vector<core::LegFeatures> legs(20, with_radius(0.06f)), others(20, with_radius(1.0f));
  return core::LegClassifier::train(legs, others, {.trees = 2, .max_depth = 2, .min_samples_per_node = 1}).to_text();
}

TEST(TrackerConfigClassifier, AModelNextToTheConfigIsLoadedWithItsThresholds) {
  const auto dir = test::scratch_dir("ssm_trk_classifier", "good");
  std::ofstream(dir / "legs_model.yaml") << tiny_model();
  std::ofstream(dir / "tracker.yaml")
      << nist_with_classifier(
             "{model: legs_model.yaml, min_leg_probability: 0.2, shield_leg_probability: 0.7, person_sure_frames: 4}");
  const auto cfg = tracker::load_tracker_config(dir / "tracker.yaml");
  ASSERT_NE(cfg.pipeline.legs.classifier, nullptr);
  EXPECT_EQ(cfg.pipeline.legs.classifier->trees(), 2);
  EXPECT_DOUBLE_EQ(cfg.pipeline.legs.min_leg_probability, 0.2);
  EXPECT_DOUBLE_EQ(cfg.pipeline.legs.shield_leg_probability, 0.7);
  EXPECT_EQ(cfg.pipeline.legs.person_sure_frames, 4);
  EXPECT_DOUBLE_EQ(cfg.pipeline.legs.classifier->leg_probability(with_radius(0.06f)), 1.0);
  EXPECT_DOUBLE_EQ(cfg.pipeline.legs.classifier->leg_probability(with_radius(1.0f)), 0.0);
}

TEST(TrackerConfigClassifier, TheShippedCellHasNone) {
  const auto cfg = tracker::load_tracker_config(test::source("config/tracker/nist.yaml"));
  EXPECT_EQ(cfg.pipeline.legs.classifier, nullptr);
}

TEST(TrackerConfigClassifier, EveryProblemIsNamedByItsKey) {
  const auto dir = test::scratch_dir("ssm_trk_classifier", "bad");
  std::ofstream(dir / "missing.yaml") << nist_with_classifier("{model: nowhere.yaml, colour: red}");
  const std::string missing = test::config_problems(dir / "missing.yaml");
  EXPECT_NE(missing.find("pipeline.legs.classifier.colour"), std::string::npos) << missing;
  EXPECT_NE(missing.find("pipeline.legs.classifier.min_leg_probability: missing"), std::string::npos) << missing;
  EXPECT_NE(missing.find("pipeline.legs.classifier.shield_leg_probability: missing"), std::string::npos) << missing;
  EXPECT_NE(missing.find("pipeline.legs.classifier.person_sure_frames: missing"), std::string::npos) << missing;
  EXPECT_NE(missing.find("pipeline.legs.classifier.model: cannot read"), std::string::npos) << missing;

  std::ofstream(dir / "garbage.yaml") << "%YAML:1.0\nsomething: else\n";
  std::ofstream(dir / "range.yaml")
      << nist_with_classifier(
             "{model: garbage.yaml, min_leg_probability: 1.5, shield_leg_probability: -0.1, person_sure_frames: 0}");
  const std::string what = test::config_problems(dir / "range.yaml");
  EXPECT_NE(what.find("pipeline.legs.classifier.min_leg_probability"), std::string::npos) << what;
  EXPECT_NE(what.find("pipeline.legs.classifier.shield_leg_probability"), std::string::npos) << what;
  EXPECT_NE(what.find("pipeline.legs.classifier.person_sure_frames: must be >= 1"), std::string::npos) << what;
  EXPECT_NE(what.find("pipeline.legs.classifier.model: " + (dir / "garbage.yaml").string() + ": leg classifier"),
            std::string::npos)
      << what;
}

}  // namespace
