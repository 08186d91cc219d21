// The tracker configuration's `static_map:` section (the online static map,
// tracker/README.md "A static map learned online") and `background: online`.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "ssm/core/base/config.hpp"
#include "tracker_config.hpp"
#include "tracker_test_util.hpp"

namespace {

using namespace ssm;

// The shipped nist.yaml with absolute paths, and without its static_map section.
std::string nist_without_static_map() {
  const std::string nist = test::nist_yaml_text();
  const std::size_t cut = nist.find("\nstatic_map:");
  EXPECT_NE(cut, std::string::npos);
  const std::size_t comment = nist.rfind("\n# The static map", cut);
  return nist.substr(0, comment != std::string::npos ? comment + 1 : cut + 1);
}

const char* kSection =
    "static_map: {cell_size_m: 0.1, extent_m: 51.2, hit_log_odds: 0.9, free_log_odds: 0.4, occupied_log_odds: 1.5,\n"
    "  min_log_odds: -2.0, max_log_odds: 3.5, decay_per_s: 0.1, free_margin_m: 0.2, max_free_range_m: 10.0,\n"
    "  track_clearance_m: 0.6, person_travel_m: 0.5, query_radius_m: 0.1, birth_max_log_odds: 0.0,\n"
    "  min_static_s: 0.5}\n";

TEST(TrackerConfigStaticMap, TheShippedSectionLoads) {
  const auto cfg = tracker::load_tracker_config(test::source("config/tracker/nist.yaml"));
  EXPECT_TRUE(cfg.static_map_configured);
  EXPECT_DOUBLE_EQ(cfg.pipeline.static_map.cell_size_m, 0.10);
  EXPECT_DOUBLE_EQ(cfg.pipeline.static_map.occupied_log_odds, 1.5);
  EXPECT_DOUBLE_EQ(cfg.pipeline.static_map.person_travel_m, 0.5);
  EXPECT_DOUBLE_EQ(cfg.pipeline.static_map.birth_max_log_odds, 0.0);
  EXPECT_TRUE(tracker::background_for(cfg, core::kOnlineBackground).online);
  EXPECT_FALSE(tracker::background_for(cfg, core::kNoBackground).online);
}

TEST(TrackerConfigStaticMap, EveryKeyIsRequiredAndEveryProblemNamed) {
  const auto dir = test::scratch_dir("ssm_trk_static_map", "cfg");
  const std::string base = nist_without_static_map();
  std::ofstream(dir / "missing.yaml") << base << "static_map: {cell_size_m: 0.1, colour: red}\n";
  const std::string missing = test::config_problems(dir / "missing.yaml");
  EXPECT_NE(missing.find("static_map.colour"), std::string::npos) << missing;
  for (const char* key : {"extent_m", "hit_log_odds", "free_log_odds", "occupied_log_odds", "min_log_odds",
                          "max_log_odds", "decay_per_s", "free_margin_m", "max_free_range_m", "track_clearance_m",
                          "person_travel_m", "query_radius_m", "birth_max_log_odds", "min_static_s"})
    EXPECT_NE(missing.find(std::string("static_map.") + key + ": missing"), std::string::npos) << key << "\n" << missing;
  EXPECT_EQ(missing.find("static_map.cell_size_m"), std::string::npos) << missing;

  std::string bad = kSection;
  bad.replace(bad.find("occupied_log_odds: 1.5"), 22, "occupied_log_odds: 4.0");   // above max_log_odds 3.5
  bad.replace(bad.find("decay_per_s: 0.1"), 16, "decay_per_s: -1");
  std::ofstream(dir / "bad.yaml") << base << bad;
  const std::string what = test::config_problems(dir / "bad.yaml");
  EXPECT_NE(what.find("static_map.occupied_log_odds: must be <= max_log_odds"), std::string::npos) << what;
  EXPECT_NE(what.find("static_map.decay_per_s: must be >= 0"), std::string::npos) << what;

  std::ofstream(dir / "good.yaml") << base << kSection << "background: online\n";
  const auto cfg = tracker::load_tracker_config(dir / "good.yaml");
  EXPECT_EQ(cfg.background_file, std::filesystem::path("online"));   // a word, not a file next to the config
  EXPECT_TRUE(cfg.static_map_configured);
}

TEST(TrackerConfigStaticMap, OnlineWithoutTheSectionIsRefused) {
  const auto dir = test::scratch_dir("ssm_trk_static_map", "none");
  std::ofstream(dir / "tracker.yaml") << nist_without_static_map() << "background: online\n";
  const auto cfg = tracker::load_tracker_config(dir / "tracker.yaml");   // the file itself is valid
  EXPECT_FALSE(cfg.static_map_configured);
  try {
    tracker::background_for(cfg, cfg.background_file);
    FAIL() << "online accepted without static_map";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("static_map"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(tracker::background_for(cfg, core::kNoBackground).none);   // `none` needs no section
}

}  // namespace
