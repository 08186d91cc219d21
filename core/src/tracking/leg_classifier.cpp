#include "ssm/core/tracking/leg_classifier.hpp"

#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>
#include <stdexcept>

namespace ssm::core::inline tracking {
namespace {

constexpr char kNodeName[] = "leg_forest";

bool finite(const LegFeatures& f) { return f.allFinite(); }

}  // namespace

struct LegClassifier::Impl {
  cv::Ptr<cv::ml::RTrees> forest;
  int leg_column = -1;   // the column of class 1 in getVotes' output
};

namespace {

// getVotes' first row holds the class labels: find "leg" (1) once.
int find_leg_column(const cv::Ptr<cv::ml::RTrees>& forest) {
  cv::Mat sample = cv::Mat::zeros(1, kLegFeatureCount, CV_32F), votes;
  forest->getVotes(sample, votes, 0);
  for (int c = 0; c < votes.cols; ++c)
    if (votes.at<int>(0, c) == 1) return c;
  throw std::invalid_argument("leg classifier: the forest has no class 1 (leg)");
}

}  // namespace

LegClassifier LegClassifier::train(const std::vector<LegFeatures>& legs, const std::vector<LegFeatures>& others,
                                   const ForestParams& params) {
  if (legs.empty() || others.empty())
    throw std::invalid_argument("leg classifier: training needs legs and others (got " +
                                std::to_string(legs.size()) + " and " + std::to_string(others.size()) + ")");
  if (params.trees < 1 || params.max_depth < 1 || params.min_samples_per_node < 1)
    throw std::invalid_argument("leg classifier: trees, max_depth and min_samples_per_node must be >= 1");
  const int rows = static_cast<int>(legs.size() + others.size());
  cv::Mat samples(rows, kLegFeatureCount, CV_32F), labels(rows, 1, CV_32S);
  int r = 0;
  for (const auto* set : {&legs, &others}) {
    for (const LegFeatures& f : *set) {
      if (!finite(f)) throw std::invalid_argument("leg classifier: sample " + std::to_string(r) + " is not finite");
      for (int k = 0; k < kLegFeatureCount; ++k) samples.at<float>(r, k) = f(k);
      labels.at<int>(r, 0) = set == &legs ? 1 : 0;
      ++r;
    }
  }
  auto impl = std::make_shared<Impl>();
  impl->forest = cv::ml::RTrees::create();
  cv::ml::RTrees& f = *impl->forest;
  f.setMaxDepth(params.max_depth);
  f.setMinSampleCount(params.min_samples_per_node);
  f.setRegressionAccuracy(0.0f);
  f.setUseSurrogates(false);
  f.setMaxCategories(2);
  f.setCalculateVarImportance(false);
  f.setActiveVarCount(0);   // sqrt(features) tried at each split
  f.setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER, params.trees, 0.0));
  if (params.balance_classes) {
    // Priors in class-label order (0 others, 1 legs), relative weights.
    const float others_w = static_cast<float>(rows) / static_cast<float>(others.size());
    const float legs_w = static_cast<float>(rows) / static_cast<float>(legs.size());
    f.setPriors((cv::Mat_<float>(1, 2) << others_w, legs_w));
  }
  cv::RNG& rng = cv::theRNG();
  const std::uint64_t saved = rng.state;
  rng.state = params.seed;
  try {
    f.train(cv::ml::TrainData::create(samples, cv::ml::ROW_SAMPLE, labels));
  } catch (const cv::Exception& e) {
    rng.state = saved;
    throw std::invalid_argument(std::string("leg classifier: training failed: ") + e.what());
  }
  rng.state = saved;
  impl->leg_column = find_leg_column(impl->forest);
  return LegClassifier(std::move(impl));
}

LegClassifier LegClassifier::from_text(const std::string& model_yaml) {
  auto impl = std::make_shared<Impl>();
  try {
    cv::FileStorage fs(model_yaml, cv::FileStorage::READ | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
    const cv::FileNode node = fs[kNodeName];
    if (node.empty()) throw std::invalid_argument(std::string("leg classifier: no '") + kNodeName + "' node");
    impl->forest = cv::Algorithm::read<cv::ml::RTrees>(node);
  } catch (const cv::Exception& e) {
    throw std::invalid_argument(std::string("leg classifier: not a model: ") + e.what());
  }
  if (!impl->forest || !impl->forest->isTrained() || !impl->forest->isClassifier())
    throw std::invalid_argument("leg classifier: the model is no trained classifier");
  if (impl->forest->getVarCount() != kLegFeatureCount)
    throw std::invalid_argument("leg classifier: the model has " + std::to_string(impl->forest->getVarCount()) +
                                " features, this build computes " + std::to_string(kLegFeatureCount));
  impl->leg_column = find_leg_column(impl->forest);
  return LegClassifier(std::move(impl));
}

std::string LegClassifier::to_text() const {
  cv::FileStorage fs(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
  fs << kNodeName << "{";
  impl_->forest->write(fs);
  fs << "}";
  return fs.releaseAndGetString();
}

double LegClassifier::leg_probability(const LegFeatures& f) const {
  if (!finite(f)) return 0.0;
  cv::Mat sample(1, kLegFeatureCount, CV_32F), votes;
  for (int k = 0; k < kLegFeatureCount; ++k) sample.at<float>(0, k) = f(k);
  impl_->forest->getVotes(sample, votes, 0);
  int total = 0;
  for (int c = 0; c < votes.cols; ++c) total += votes.at<int>(1, c);
  return total > 0 ? static_cast<double>(votes.at<int>(1, impl_->leg_column)) / total : 0.0;
}

int LegClassifier::trees() const { return static_cast<int>(impl_->forest->getRoots().size()); }

}  // namespace ssm::core::tracking
