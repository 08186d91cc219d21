// ssm_train_legs --pos BAG TOPIC ... --neg BAG TOPIC ... -o MODEL.yaml: trains
// the tracker's leg classifier on labelled ROS 1 bags (README.md).
// Exit status: 0 trained and written, 2 unusable input (CLI11's own codes for usage errors).
#include <CLI/CLI.hpp>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "train.hpp"

namespace {

namespace fs = std::filesystem;
using namespace ssm::tools::train_legs;
using ssm::core::LegClassifier;

constexpr std::array<const char*, ssm::core::kLegFeatureCount> kFeatureNames{
    "points", "width_m", "spread_m", "thickness_m", "linearity", "circle_radius_m", "circle_residual_m", "bulge_m",
    "boundary_length_m", "boundary_regularity_m", "range_m", "inscribed_angle_mean_rad", "inscribed_angle_std_rad"};

// Pairs of BAG TOPIC from a repeatable two-value option.
std::vector<BagTopic> pairs(const std::vector<std::string>& flat) {
  std::vector<BagTopic> out;
  for (std::size_t i = 0; i + 1 < flat.size(); i += 2) out.push_back({flat[i], flat[i + 1]});
  return out;
}

// A file written next to its destination and renamed over it only when whole,
// so that a failed run leaves no partial output; removed unless committed.
class AtomicFile {
 public:
  explicit AtomicFile(fs::path dest)
      : dest_(std::move(dest)), temp_(dest_.parent_path() / ("." + dest_.filename().string() + ".part" + std::to_string(::getpid()))) {}
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile() {
    std::error_code ec;
    if (!committed_) fs::remove(temp_, ec);
  }
  void write(const std::string& text) {
    std::ofstream f(temp_, std::ios::binary | std::ios::trunc);
    f << text;
    f.close();
    if (!f) throw TrainError(dest_.string() + ": cannot write " + temp_.string() + ": " + std::strerror(errno));
  }
  void commit() {
    std::error_code ec;
    fs::rename(temp_, dest_, ec);
    if (ec) throw TrainError(dest_.string() + ": cannot create: " + ec.message());
    committed_ = true;
  }

 private:
  fs::path dest_, temp_;
  bool committed_ = false;
};

std::string features_csv(const std::vector<const std::vector<BagSamples>*>& sets) {
  std::ostringstream o;
  o.precision(9);
  o << "bag,topic,leg,scan,first_beam";
  for (const char* n : kFeatureNames) o << ',' << n;
  o << '\n';
  for (const auto* set : sets)
    for (const auto& b : *set)
      for (const auto& s : b.samples) {
        o << b.source.bag.string() << ',' << b.source.topic << ',' << (b.positive ? 1 : 0) << ',' << s.scan << ','
          << s.first_beam;
        for (int i = 0; i < ssm::core::kLegFeatureCount; ++i) o << ',' << s.features[i];
        o << '\n';
      }
  return o.str();
}

void print_bags(const char* title, const std::vector<BagSamples>& bags, const LegClassifier& c) {
  std::printf("%s:\n", title);
  for (const auto& b : bags) {
    const auto k = confusion(c, {b});
    if (b.positive)
      std::printf("  + %s %s: %lld scans (%lld with %lld positions, %lld matched), %lld clusters, %zu legs, %.1f %% kept\n",
                  b.source.bag.string().c_str(), b.source.topic.c_str(), b.scans, b.scans_used, b.positions,
                  b.positions_matched, b.clusters, b.samples.size(), 100.0 * k.legs_kept_fraction());
    else
      std::printf("  - %s %s: %lld scans, %lld clusters, %zu others kept, %.1f %% rejected\n",
                  b.source.bag.string().c_str(), b.source.topic.c_str(), b.scans, b.clusters, b.samples.size(),
                  100.0 * k.others_rejected_fraction());
  }
  const auto k = confusion(c, bags);
  std::printf("  legs kept %lld / %lld (%.1f %%), others rejected %lld / %lld (%.1f %%) at p >= %.2f\n", k.legs_kept,
              k.legs, 100.0 * k.legs_kept_fraction(), k.others_rejected, k.others, 100.0 * k.others_rejected_fraction(),
              kLegThreshold);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Trains the tracker's leg classifier (a random forest over leg_features) on ROS 1 bags: "
               "annotated leg clusters of positive bags, every cluster of negative bags.\n"
               "Exit status: 0 written, 2 unusable input (nothing written)."};
  std::vector<std::string> pos, neg, test_pos, test_neg;
  CollectParams cp;
  ssm::core::ForestParams fp;
  std::string out, csv;
  const auto pair_option = [&](const char* name, std::vector<std::string>& v, const char* what) {
    return app.add_option(name, v, what)->type_name("BAG TOPIC")->expected(2)->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  };
  pair_option("--pos", pos, "positive bag and its LaserScan topic (repeatable)")->required();
  pair_option("--neg", neg, "negative bag and its LaserScan topic (repeatable)")->required();
  pair_option("--test-pos", test_pos, "positive bag for the test confusion only (repeatable)");
  pair_option("--test-neg", test_neg, "negative bag for the test confusion only (repeatable)");
  app.add_option("--positions-topic", cp.positions_topic, "geometry_msgs/PoseArray of the leg clusters (laser frame)")
      ->capture_default_str();
  app.add_option("--jump-m", cp.segment.jump_m, "new cluster where consecutive echoes are farther apart")
      ->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--min-points", cp.segment.min_points, "fewer echoes: cluster dropped")
      ->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--max-width-m", cp.segment.max_width_m, "wider first to last echo: cluster dropped")
      ->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--match-m", cp.match_m, "a positive cluster's centroid within this of a position is a leg")
      ->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--undersample-negative", cp.undersample_negative, "keep every N-th negative cluster")
      ->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--trees", fp.trees, "trees in the forest")->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--max-depth", fp.max_depth, "depth of a tree")->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--features-csv", csv, "also write every sample's features and label here");
  app.add_option("-o,--output", out, "the model (OpenCV YAML), written only when training succeeds")->required();
  CLI11_PARSE(app, argc, argv);
  // CLI11 lets "--pos BAG --neg ..." through with one value: every pair option is checked here.
  for (const auto& [name, v] : {std::pair{"--pos", &pos}, {"--neg", &neg}, {"--test-pos", &test_pos}, {"--test-neg", &test_neg}})
    if (v->size() % 2 != 0) {
      std::fprintf(stderr, "ssm_train_legs: %s takes BAG TOPIC (got %zu values)\n", name, v->size());
      return 2;
    }

  try {
    const auto load = [&](const std::vector<std::string>& flat, bool positive) {
      std::vector<BagSamples> bags;
      for (const auto& s : pairs(flat)) bags.push_back(collect_samples(s, positive, cp));
      return bags;
    };
    auto train_set = load(pos, true);
    for (auto& b : load(neg, false)) train_set.push_back(std::move(b));
    auto test_set = load(test_pos, true);
    for (auto& b : load(test_neg, false)) test_set.push_back(std::move(b));

    const auto legs = features_of(train_set, true), others = features_of(train_set, false);
    const auto model = LegClassifier::train(legs, others, fp);
    const auto text = model.to_text();
    // What is written must load: checked before anything is renamed into place.
    const auto reloaded = LegClassifier::from_text(text);

    AtomicFile model_file(out);
    model_file.write(text);
    std::optional<AtomicFile> csv_file;
    if (!csv.empty()) {
      csv_file.emplace(csv);
      csv_file->write(features_csv({&train_set, &test_set}));
    }
    model_file.commit();
    if (csv_file) csv_file->commit();

    std::printf("ssm_train_legs: %d trees (max depth %d) on %zu legs and %zu others -> %s\n", reloaded.trees(),
                fp.max_depth, legs.size(), others.size(), out.c_str());
    print_bags("training", train_set, reloaded);
    if (!test_set.empty()) print_bags("test", test_set, reloaded);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ssm_train_legs: %s\n", e.what());
    return 2;
  }
}
