// The tracker configuration's `pipeline.tracks.gait:` section (the walker's
// gait, core/tracking/gait.hpp; tracker/README.md "Person tracks").
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "ssm/core/base/config.hpp"
#include "tracker_config.hpp"
#include "tracker_test_util.hpp"

namespace {

using namespace ssm;

// The shipped nist.yaml with absolute paths and its gait section replaced by `gait`.
std::string nist_with_gait(const std::string& gait) {
  const std::string nist = test::nist_yaml_text();
  const std::size_t from = nist.find("    gait:");
  const std::size_t to = nist.find("  visibility:", from);
  EXPECT_NE(from, std::string::npos);
  EXPECT_NE(to, std::string::npos);
  return nist.substr(0, from) + gait + nist.substr(to);
}

std::string problems_of(const std::string& yaml) {
  const auto dir = test::scratch_dir("ssm_trk_gait", "cfg");
  std::ofstream(dir / "tracker.yaml") << yaml;
  return test::config_problems(dir / "tracker.yaml");
}

TEST(TrackerConfigGait, TheShippedSectionLoadsItsValues) {
  const auto cfg = tracker::load_tracker_config(test::source("config/tracker/nist.yaml"));
  const auto& g = cfg.pipeline.tracks.gait;
  // The values written in config/tracker/nist.yaml.
  EXPECT_DOUBLE_EQ(g.still_m, 0.03);
  EXPECT_DOUBLE_EQ(g.min_speed_m_s, 0.4);
  EXPECT_DOUBLE_EQ(g.min_swing_s, 0.15);
  EXPECT_DOUBLE_EQ(g.gait_still_s, 0.12);
  EXPECT_DOUBLE_EQ(g.gait_memory_s, 0.5);
  EXPECT_DOUBLE_EQ(g.meas_var_m2, 0.02);
  EXPECT_DOUBLE_EQ(g.swing_speed_factor, 2.0);
  EXPECT_DOUBLE_EQ(g.landing_ahead_m, 0.1);
}

TEST(TrackerConfigGait, AValueGivenIsUsed) {
  const auto dir = test::scratch_dir("ssm_trk_gait", "given");
  std::ofstream(dir / "tracker.yaml") << nist_with_gait("    gait: {meas_var_m2: 0.05, still_m: 0.05}\n");
  const auto cfg = tracker::load_tracker_config(dir / "tracker.yaml");
  EXPECT_DOUBLE_EQ(cfg.pipeline.tracks.gait.meas_var_m2, 0.05);
  EXPECT_DOUBLE_EQ(cfg.pipeline.tracks.gait.still_m, 0.05);
}

TEST(TrackerConfigGait, EveryProblemIsNamedByItsKey) {
  const std::string p = problems_of(
      nist_with_gait("    gait: {still_m: -0.01, min_speed_m_s: 0, meas_var_m2: 0.001, landing_ahead_m: -0.1, stride: 2}\n"));
  for (const char* key : {"tracks.gait.still_m", "tracks.gait.min_speed_m_s", "tracks.gait.meas_var_m2",
                          "tracks.gait.landing_ahead_m", "tracks.gait.stride"})
    EXPECT_NE(p.find(key), std::string::npos) << key << " not in:\n" << p;
}

}  // namespace
