// ssm_train_legs end to end: tiny positive and negative bags written with the
// ssm_import tests' bag writer, the binary run on them, its exit status, its
// output and its refusals.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "bag_builder.hpp"
#include "ros_msgs.hpp"
#include "ssm/core/tracking/leg_classifier.hpp"
#include "train.hpp"

namespace ssm::tools::train_legs {
namespace {

namespace fs = std::filesystem;
namespace b = test::bag;
using b::BagBuilder;
using b::Bytes;

constexpr std::uint64_t kMs = 1'000'000;   // ns
constexpr std::uint64_t kT0 = 100'000 * kMs;
constexpr double kIncrementRad = 0.01;
constexpr double kAngleMinRad = -0.5;
constexpr int kBeams = 101;

const b::Conn kTrainingScan{0, "/training_scan", rosbag::kLaserScanType, rosbag::kLaserScanMd5, "Header header\n..."};
const b::Conn kPositions{1, "/leg_cluster_positions", rosbag::kPoseArrayType, rosbag::kPoseArrayMd5,
                         "Header header\ngeometry_msgs/Pose[] poses\n..."};
const b::Conn kNegScan{0, "/scan", rosbag::kLaserScanType, rosbag::kLaserScanMd5, "Header header\n..."};

Bytes pose_array(const std::vector<core::Point2>& positions) {
  Bytes out;
  b::header(out, 0, 0, "laser_frame");
  b::put32(out, static_cast<std::uint32_t>(positions.size()));
  for (const auto& p : positions) b::pose(out, p.x_m, p.y_m);
  return out;
}

b::Scan empty_scan() {
  b::Scan s;
  s.angle_min = static_cast<float>(kAngleMinRad);
  s.angle_increment = static_cast<float>(kIncrementRad);
  s.angle_max = static_cast<float>(kAngleMinRad + (kBeams - 1) * kIncrementRad);
  s.range_min = 0.05f;
  s.range_max = 10.0f;
  s.ranges.assign(kBeams, 0.0f);   // no echo
  return s;
}
double beam_angle(int i) { return static_cast<float>(kAngleMinRad) + i * static_cast<double>(static_cast<float>(kIncrementRad)); }

// A leg: a circle of 6 cm radius `range_m` away at `bearing_rad`; returns the centroid of its echoes.
core::Point2 add_leg(b::Scan& s, double range_m, double bearing_rad) {
  constexpr double kRadiusM = 0.06;
  core::Point2 sum{0, 0};
  int n = 0;
  for (int i = 0; i < kBeams; ++i) {
    const double d = std::sin(beam_angle(i) - bearing_rad) * range_m;
    if (std::abs(d) >= kRadiusM) continue;
    const float r = static_cast<float>(std::cos(beam_angle(i) - bearing_rad) * range_m - std::sqrt(kRadiusM * kRadiusM - d * d));
    s.ranges[i] = r;
    sum = sum + core::Point2{r * std::cos(beam_angle(i)), r * std::sin(beam_angle(i))};
    ++n;
  }
  return (1.0 / n) * sum;
}
// A flat board at `range_m` across beams [first, first + n).
void add_board(b::Scan& s, double range_m, int first, int n) {
  for (int i = first; i < first + n; ++i) s.ranges[i] = static_cast<float>(range_m / std::cos(beam_angle(i)));
}

// Positive: scans with a leg (annotated) and a board (not used); the first
// scan comes before any annotation and is not used either.
Bytes positive_bag(bool with_positions = true, double annotation_offset_m = 0.0) {
  BagBuilder bb;
  bb.begin_chunk(BagBuilder::Compression::kNone);
  for (int k = 0; k < 30; ++k) {
    auto s = empty_scan();
    const auto leg = add_leg(s, 1.0 + 0.05 * k, -0.3 + 0.01 * k);
    add_board(s, 3.0, 80, 8);
    const auto t = kT0 + static_cast<std::uint64_t>(k) * 100 * kMs;
    if (with_positions && k > 0) bb.message(kPositions, t, pose_array({{leg.x_m + annotation_offset_m, leg.y_m}}));
    bb.message(kTrainingScan, t + kMs, b::laser_scan(s));
  }
  bb.end_chunk();
  return bb.finish();
}

// Negative: boards only.
Bytes negative_bag() {
  BagBuilder bb;
  bb.begin_chunk(BagBuilder::Compression::kBz2);
  for (int k = 0; k < 30; ++k) {
    auto s = empty_scan();
    add_board(s, 1.0 + 0.05 * k, 10, 10 + k % 5);
    add_board(s, 2.5, 60, 6 + k % 4);
    bb.message(kNegScan, kT0 + static_cast<std::uint64_t>(k) * 100 * kMs, b::laser_scan(s));
  }
  bb.end_chunk();
  return bb.finish();
}

class TrainLegsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("ssm_train_legs_test_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const Bytes& bytes, const std::string& name) {
    const auto p = dir_ / name;
    std::ofstream(p, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    return p;
  }
  // Runs the binary; returns its exit status, its stdout and stderr in out_, err_.
  int run(const std::string& args) {
    const std::string cmd = std::string(SSM_TRAIN_LEGS_BIN) + " " + args + " >" + (dir_ / "stdout.txt").string() +
                            " 2>" + (dir_ / "stderr.txt").string();
    const int rc = std::system(cmd.c_str());
    out_ = slurp(dir_ / "stdout.txt");
    err_ = slurp(dir_ / "stderr.txt");
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  }
  static std::string slurp(const fs::path& p) {
    std::stringstream s;
    s << std::ifstream(p).rdbuf();
    return s.str();
  }
  // Nothing but the inputs and the captured streams in the directory.
  void expect_no_output(int inputs) const {
    EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator{}), inputs + 2) << "output left behind";
  }
  fs::path dir_;
  std::string out_, err_;
};

TEST_F(TrainLegsTest, SamplesOfAPositiveAndANegativeBag) {
  const auto pos = write(positive_bag(), "pos.bag");
  const auto neg = write(negative_bag(), "neg.bag");
  CollectParams p;
  const auto legs = collect_samples({pos, "/training_scan"}, true, p);
  EXPECT_EQ(legs.scans, 30);
  EXPECT_EQ(legs.scans_used, 29);   // the first came before any annotation
  EXPECT_EQ(legs.position_arrays, 29);
  EXPECT_EQ(legs.clusters, 2 * 29);  // the leg and the board
  EXPECT_EQ(legs.positions, 29);
  EXPECT_EQ(legs.positions_matched, 29);
  EXPECT_EQ(legs.samples.size(), 29u);
  EXPECT_EQ(legs.samples.front().scan, 1);
  p.undersample_negative = 4;
  const auto others = collect_samples({neg, "/scan"}, false, p);
  EXPECT_EQ(others.clusters, 60);
  EXPECT_EQ(others.samples.size(), 15u);   // 1st, 5th, ... of 60
}

TEST_F(TrainLegsTest, TheToolTrainsAModelThatLoads) {
  const auto pos = write(positive_bag(), "pos.bag");
  const auto neg = write(negative_bag(), "neg.bag");
  const auto model = dir_ / "model.yaml";
  const auto csv = dir_ / "features.csv";
  ASSERT_EQ(run("--pos " + pos.string() + " /training_scan --neg " + neg.string() + " /scan --neg " + neg.string() +
                " /scan --undersample-negative 1 --trees 7 --max-depth 4 --test-pos " + pos.string() +
                " /training_scan --features-csv " + csv.string() + " -o " + model.string()),
            0)
      << err_;
  const auto c = core::LegClassifier::from_text(slurp(model));
  EXPECT_EQ(c.trees(), 7);
  EXPECT_NE(out_.find("on 29 legs and 120 others"), std::string::npos) << out_;
  EXPECT_NE(out_.find("test:"), std::string::npos) << out_;
  EXPECT_NE(out_.find("legs kept 29 / 29"), std::string::npos) << out_;   // separable: boards against arcs
  // Header + 29 + 120 training samples + 29 test samples.
  const auto text = slurp(csv);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1 + 29 + 120 + 29);
  EXPECT_EQ(text.rfind("bag,topic,leg,scan,first_beam,points,width_m,", 0), 0u);
}

TEST_F(TrainLegsTest, UnusableInputExitsTwoNamingBagAndTopicAndWritesNothing) {
  const auto pos = write(positive_bag(), "pos.bag");
  const auto neg = write(negative_bag(), "neg.bag");
  const auto model = dir_ / "model.yaml";
  // A topic the bag does not have.
  EXPECT_EQ(run("--pos " + pos.string() + " /training_scan --neg " + neg.string() + " /rear_scan -o " + model.string()), 2);
  EXPECT_NE(err_.find(neg.string() + ": no topic /rear_scan (LaserScan topics: /scan)"), std::string::npos) << err_;
  // A positive bag without annotations.
  const auto bare = write(positive_bag(false), "bare.bag");
  EXPECT_EQ(run("--pos " + bare.string() + " /training_scan --neg " + neg.string() + " /scan -o " + model.string()), 2);
  EXPECT_NE(err_.find(bare.string() + ": positive bag without the positions topic /leg_cluster_positions"),
            std::string::npos) << err_;
  // Annotations that match no cluster: no samples.
  const auto off = write(positive_bag(true, 0.2), "off.bag");
  EXPECT_EQ(run("--pos " + off.string() + " /training_scan --neg " + neg.string() + " /scan -o " + model.string()), 2);
  EXPECT_NE(err_.find(off.string() + " /training_scan: no samples"), std::string::npos) << err_;
  // A cut bag: the reader's text.
  const auto full = negative_bag();
  const auto cut = write(Bytes(full.begin(), full.begin() + 4200), "cut.bag");
  EXPECT_EQ(run("--pos " + pos.string() + " /training_scan --neg " + cut.string() + " /scan -o " + model.string()), 2);
  EXPECT_NE(err_.find(cut.string() + ": byte 4109: truncated"), std::string::npos) << err_;
  EXPECT_NE(err_.find("(reading /scan)"), std::string::npos) << err_;
  // A scan topic of another type.
  EXPECT_EQ(run("--pos " + pos.string() + " /leg_cluster_positions --neg " + neg.string() + " /scan -o " + model.string()), 2);
  EXPECT_NE(err_.find("topic /leg_cluster_positions is geometry_msgs/PoseArray"), std::string::npos) << err_;
  expect_no_output(5);
}

}  // namespace
}  // namespace ssm::tools::train_legs
