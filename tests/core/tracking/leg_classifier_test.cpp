#include "ssm/core/tracking/leg_classifier.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

using namespace ssm::core;

namespace {

// A leg's front (half a circle of radius_m, 2-4 m away) or a flat board
// (width_m), both with 1 cm range noise: the two shapes the forest must
// tell apart.
LegFeatures arc(std::mt19937& rng, double radius_m) {
  std::normal_distribution<double> noise(0.0, 0.01);
  std::uniform_real_distribution<double> range(2.0, 4.0);
  const double cx = range(rng);
  std::vector<Point2> pts;
  for (int i = 0; i <= 8; ++i) {
    const double a = M_PI / 2 + M_PI * i / 8.0;
    pts.push_back({cx + radius_m * std::cos(a) + noise(rng), radius_m * std::sin(a)});
  }
  return leg_features(pts, {0.0, 0.0});
}

LegFeatures board(std::mt19937& rng, double width_m) {
  std::normal_distribution<double> noise(0.0, 0.01);
  std::uniform_real_distribution<double> range(2.0, 4.0);
  const double x = range(rng);
  std::vector<Point2> pts;
  for (int i = 0; i <= 8; ++i) pts.push_back({x + noise(rng), -width_m / 2 + width_m * i / 8.0});
  return leg_features(pts, {0.0, 0.0});
}

struct Sets {
  std::vector<LegFeatures> legs, others;
};

Sets make_sets(unsigned seed, int n) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> radius(0.05, 0.08), width(0.1, 0.35);
  Sets s;
  for (int i = 0; i < n; ++i) {
    s.legs.push_back(arc(rng, radius(rng)));
    s.others.push_back(board(rng, width(rng)));
  }
  return s;
}

}  // namespace

TEST(LegClassifier, TellsALegsArcFromABoardItWasNotTrainedOn) {
  const Sets train = make_sets(1, 200), test = make_sets(2, 100);
  const LegClassifier c = LegClassifier::train(train.legs, train.others);
  EXPECT_EQ(c.trees(), ForestParams{}.trees);
  int legs_kept = 0, boards_rejected = 0;
  for (const auto& f : test.legs) legs_kept += c.leg_probability(f) >= 0.5;
  for (const auto& f : test.others) boards_rejected += c.leg_probability(f) < 0.5;
  EXPECT_GE(legs_kept, 95);
  EXPECT_GE(boards_rejected, 95);
}

TEST(LegClassifier, TheModelSurvivesItsTextAndTrainingIsRepeatable) {
  const Sets train = make_sets(3, 100), test = make_sets(4, 20);
  const LegClassifier c = LegClassifier::train(train.legs, train.others, {.trees = 20, .max_depth = 8});
  const std::string text = c.to_text();
  const LegClassifier back = LegClassifier::from_text(text);
  EXPECT_EQ(back.trees(), 20);
  for (const auto& f : test.legs) EXPECT_DOUBLE_EQ(back.leg_probability(f), c.leg_probability(f));
  for (const auto& f : test.others) EXPECT_DOUBLE_EQ(back.leg_probability(f), c.leg_probability(f));
  // The same data give the same forest: a benchmark's model can be re-made.
  EXPECT_EQ(LegClassifier::train(train.legs, train.others, {.trees = 20, .max_depth = 8}).to_text(), text);
}

TEST(LegClassifier, BadInputIsRefusedOrScoredZero) {
  const Sets s = make_sets(5, 30);
  EXPECT_THROW(LegClassifier::train({}, s.others), std::invalid_argument);
  EXPECT_THROW(LegClassifier::train(s.legs, {}), std::invalid_argument);
  std::vector<LegFeatures> bad = s.legs;
  bad[3](kWidth) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(LegClassifier::train(bad, s.others), std::invalid_argument);
  EXPECT_THROW(LegClassifier::from_text("not: a model\n"), std::invalid_argument);
  EXPECT_THROW(LegClassifier::from_text("%YAML:1.0\nleg_forest: { x: 1 }\n"), std::invalid_argument);
  const LegClassifier c = LegClassifier::train(s.legs, s.others, {.trees = 5});
  LegFeatures nan = s.legs[0];
  nan(kBulge) = std::numeric_limits<float>::infinity();
  EXPECT_EQ(c.leg_probability(nan), 0.0);
}
