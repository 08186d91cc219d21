#include "ssm/core/tracking/background.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "ssm/core/base/config.hpp"
#include "cell/tracker_test_cell.hpp"

using namespace ssm::core;

namespace {
std::filesystem::path temp_file(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("ssm_bg_" + std::to_string(::getpid()) + name);
}
}  // namespace

TEST(Background, KeepsTheNearestEchoPerBeam) {
  const auto cell = ssm::test::nist_cell();
  BackgroundRecorder rec(cell);
  const auto& s = cell.scanners[0];
  Scan a{s.id, 1, s.angle_min_rad(), s.resolution_rad, std::vector<float>(s.beam_count(), 0.0f)};
  Scan b = a;
  a.ranges_m[10] = 5.0f;
  b.ranges_m[10] = 4.0f;
  b.ranges_m[11] = 3.0f;
  a.ranges_m[12] = 0.01f;   // below range_min: not an echo
  EXPECT_TRUE(rec.add(a));
  EXPECT_TRUE(rec.add(b));
  EXPECT_FALSE(rec.add(Scan{"nope", 1, 0, 0, {}}));
  const Background bg = rec.result();
  EXPECT_EQ(rec.frames("left"), 2);
  EXPECT_EQ(bg.frames, 0);   // "right" got nothing
  EXPECT_FLOAT_EQ(bg.find("left")->ranges_m[10], 4.0f);
  EXPECT_FLOAT_EQ(bg.find("left")->ranges_m[11], 3.0f);
  EXPECT_FLOAT_EQ(bg.find("left")->ranges_m[12], 0.0f);
}

TEST(Background, SaveLoadRoundTripAndGeometryCheck) {
  const auto cell = ssm::test::nist_cell();
  const Background bg = ssm::test::empty_background(cell);
  const auto file = temp_file("rt.yaml");
  save_background(bg, file);
  const Background back = load_background(file);
  ASSERT_EQ(back.scanners.size(), 2u);
  EXPECT_EQ(back.scanners[1].id, "right");
  EXPECT_EQ(back.scanners[1].ranges_m.size(), 1081u);
  for (std::size_t i = 0; i < 1081; ++i)
    ASSERT_NEAR(back.scanners[1].ranges_m[i], bg.scanners[1].ranges_m[i], 1e-5) << i;
  EXPECT_TRUE(background_mismatches(back, cell).empty());
  // The same background for a moved scanner and another resolution is refused.
  CellConfig moved = cell;
  moved.scanners[0].pose.x_m += 0.05;
  moved.scanners[1].resolution_rad = deg_to_rad(0.5);
  const auto m = background_mismatches(back, moved);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_NE(m[0].find("pose"), std::string::npos) << m[0];
  EXPECT_NE(m[1].find("beam_count 1081 (cell 541)"), std::string::npos) << m[1];
  std::filesystem::remove(file);
}

TEST(Background, BadFileListsEveryProblem) {
  const auto file = temp_file("bad.yaml");
  std::ofstream(file) << "background:\n  version: 1\n  frames: 3\n  scanners:\n"
                         "    - {id: left, beam_count: 3, angle_min_rad: 0, angle_increment_rad: 0.1,\n"
                         "       pose: {x: 0, y: 0, yaw_deg: 0}, ranges_m: [1, -2]}\n";
  try {
    load_background(file);
    FAIL() << "no error";
  } catch (const ssm::config::ConfigError& e) {
    const std::string what = e.errors().to_string();
    EXPECT_NE(what.find("background.scanners[0].ranges_m: has 2 values, beam_count is 3"), std::string::npos) << what;
    EXPECT_NE(what.find("ranges_m[1]"), std::string::npos) << what;
  }
  std::filesystem::remove(file);
}

TEST(Background, ForegroundIsShorterThanBackgroundByTheTolerance) {
  ScannerConfig s;
  s.range_min_m = 0.05;
  s.range_max_m = 20;
  EXPECT_TRUE(is_foreground(2.0f, 3.0f, 0.1, s));
  EXPECT_FALSE(is_foreground(2.95f, 3.0f, 0.1, s));   // on the background object
  EXPECT_FALSE(is_foreground(3.5f, 3.0f, 0.1, s));
  EXPECT_TRUE(is_foreground(8.0f, 0.0f, 0.1, s));     // background never had an echo
  EXPECT_FALSE(is_foreground(0.0f, 0.0f, 0.1, s));    // no echo now
}
