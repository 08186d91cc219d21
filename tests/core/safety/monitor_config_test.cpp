// The monitor's decision keys from their one table: the shipped file's keys
// read, every problem by key path, validate() by key on a config in hand, and
// the mode names spelled once.
#include "ssm/core/safety/monitor_config.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

#include "ssm/core/base/config_table.hpp"
#include "monitor_test_util.hpp"

namespace ssm::core {
namespace {

// The decision keys of a valid config (the worked example's numbers).
const char* const kValid = R"(
mode: static
t_r_s: 0.41
a_m_s2: 5.0
c_h_m: 0.5
c_r_m: 0.4
k_h_static_m_s: 2.0
human_speed_floor_m_s: 0.0
k_sigma: 2.0
hysteresis_m: 0.2
hold_time_s: 1.0
max_future_skew_s: 0.05
timeouts: {tracks_s: 0.3, robot_s: 0.2, occlusion_s: 0.5}
slow: {enabled: true, caps_m_s: [0.1, 0.25], min_cap_m_s: 0.1}
degraded: {extra_margin_m: 0.3, max_speed_m_s: 0.25}
occlusion: {policy: ignore, min_area_m2: 0.05}
danger_index: {enabled: false}
)";

std::vector<std::string> read_problems(const YAML::Node& node, MonitorConfig& c) {
  config::Errors errors;
  monitor_config_table()->read(config::Reader(node, "ssm_monitor", errors), c);
  std::vector<std::string> out;
  for (const auto& p : errors.problems()) out.push_back(p.key + ": " + p.what);
  return out;
}

TEST(MonitorConfig, TheShippedFilesDecisionKeysRead) {
  const YAML::Node root = YAML::LoadFile(std::string(SSM_SOURCE_DIR) + "/config/ssm_monitor/nist.yaml");
  MonitorConfig c;
  config::Errors errors;
  // The process's own keys share the mapping: read the decision keys only.
  monitor_config_table()->read_keys(config::Reader(root["ssm_monitor"], "ssm_monitor", errors), c);
  ASSERT_TRUE(errors.empty()) << errors.to_string();
  EXPECT_EQ(c.mode, SeparationMode::kDynamic);
  EXPECT_DOUBLE_EQ(c.t_r_s, 0.41);
  EXPECT_DOUBLE_EQ(c.tracks_timeout_s, 0.5);
  EXPECT_EQ(c.slow_caps_m_s, (std::vector<double>{1.5, 1.0, 0.75, 0.5, 0.35, 0.25, 0.15, 0.1}));
  EXPECT_EQ(c.occlusion_policy, OcclusionPolicy::kSlow);
  EXPECT_EQ(c.protected_area.size(), 4u);
  ASSERT_TRUE(c.danger.enabled);
  EXPECT_DOUBLE_EQ(c.danger.params.critical_force_n, 130.0);  // body_region: head
  // a_c = g (250 / 0.025)^(1/2.5) = 9.80665 * 10^1.6 = 390.41 m/s^2.
  EXPECT_NEAR(c.danger.params.critical_accel_m_s2, 390.41, 0.01);
  EXPECT_DOUBLE_EQ(c.danger.params.impact.robot_mass_kg, 20.0);
  EXPECT_FALSE(c.danger.mass_matrix_kg);
  EXPECT_EQ(validate(c), "");
}

TEST(MonitorConfig, EveryProblemIsListedByItsKey) {
  MonitorConfig c;
  ASSERT_EQ(read_problems(YAML::Load(kValid), c), std::vector<std::string>{});
  EXPECT_EQ(c.slow_caps_m_s, (std::vector<double>{0.25, 0.1}));  // descending after reading
  YAML::Node bad = YAML::Load(kValid);
  bad["mode"] = "fast";
  bad["a_m_s2"] = -5.0;
  bad["timeouts"].remove("robot_s");
  bad["slow"]["caps_m_s"][1] = -0.1;
  bad["occlusion"]["policy"] = "sometimes";
  bad["degraded"]["extra"] = 1;
  bad["protected_area"] = YAML::Load("[[0, 0], [1, 0]]");
  EXPECT_EQ(read_problems(bad, c), (std::vector<std::string>{
                                       "ssm_monitor.mode: must be one of static|dynamic|directional, got 'fast'",
                                       "ssm_monitor.a_m_s2: must be > 0, got -5.000000",
                                       "ssm_monitor.timeouts.robot_s: missing (required number)",
                                       "ssm_monitor.slow.caps_m_s[1]: must be > 0, got -0.100000",
                                       "ssm_monitor.degraded.extra: unknown key",
                                       "ssm_monitor.occlusion.policy: must be one of ignore|slow|stop, got 'sometimes'",
                                       "ssm_monitor.protected_area: must be a list of at least 3 [x, y] vertices",
                                   }));
}

TEST(MonitorConfig, TheDangerIndexNeedsEveryKeyOnceEnabled) {
  YAML::Node y = YAML::Load(kValid);
  y["danger_index"] = YAML::Load(R"({enabled: true, use_as_slow_cap: false,
      weights: {distance: 0.4, force: 0.3, accel: 0.3}, stop_time_s: 0.51, body_region: knee,
      critical_force_n: 130, hic_limit: 250, hic_duration_s: 0.025, impact_model: hic, human_mass_kg: 5,
      stiffness_n_m: 250000, mass_matrix_kg: [[1, 0, 0], [0, -1, 0], [0, 0, 1]]})");
  MonitorConfig c;
  EXPECT_EQ(read_problems(y, c),
            (std::vector<std::string>{
                "ssm_monitor.danger_index.critical_force_n: give exactly one of critical_force_n or body_region",
                "ssm_monitor.danger_index.mass_matrix_kg: must be symmetric positive definite"}));
  y["danger_index"].remove("critical_force_n");
  y["danger_index"]["mass_matrix_kg"][1][1] = 30;
  EXPECT_EQ(read_problems(y, c),
            (std::vector<std::string>{"ssm_monitor.danger_index.body_region: unknown region 'knee' (head, hand, "
                                      "arm, back, maxilla, standard)"}));
  y["danger_index"]["body_region"] = "hand";
  EXPECT_TRUE(read_problems(y, c).empty());
  EXPECT_DOUBLE_EQ(c.danger.params.critical_force_n, 140.0);
  EXPECT_EQ(c.danger.params.model, ImpactModel::kHicDuration);
  ASSERT_TRUE(c.danger.mass_matrix_kg);
  EXPECT_DOUBLE_EQ((*c.danger.mass_matrix_kg)(1, 1), 30.0);
  EXPECT_EQ(validate(c), "");
  // `{enabled: false}` needs nothing else; with another key every key is required.
  y["danger_index"] = YAML::Load("{enabled: false, stop_time_s: 0.5}");
  const auto why = read_problems(y, c);
  ASSERT_GE(why.size(), 2u);
  EXPECT_EQ(why[0], "ssm_monitor.danger_index.use_as_slow_cap: missing (required true/false)");
  EXPECT_EQ(why[1], "ssm_monitor.danger_index.weights: missing (required section)");
}

TEST(MonitorConfig, ValidateNamesEachBadValueByItsKey) {
  EXPECT_EQ(validate(testing::worked_example_config()), "");
  const auto why = [](auto spoil) {
    MonitorConfig c = testing::worked_example_config();
    spoil(c);
    return validate(c);
  };
  EXPECT_EQ(why([](MonitorConfig& c) { c.t_r_s = std::nan(""); }), "t_r_s: must be finite");
  EXPECT_EQ(why([](MonitorConfig& c) { c.a_m_s2 = 0.0; }), "a_m_s2: must be > 0, got 0.000000");
  EXPECT_EQ(why([](MonitorConfig& c) {
              c.c_r_m = -0.1;
              c.robot_timeout_s = 0.0;
            }),
            "c_r_m: must be >= 0, got -0.100000; timeouts.robot_s: must be > 0, got 0.000000");
  EXPECT_EQ(why([](MonitorConfig& c) { c.slow_caps_m_s = {0.25, -1.0}; }),
            "slow.caps_m_s[1]: must be > 0, got -1.000000");
  EXPECT_EQ(why([](MonitorConfig& c) { c.mode = static_cast<SeparationMode>(7); }),
            "mode: must be one of static|dynamic|directional");
  EXPECT_EQ(why([](MonitorConfig& c) { c.protected_area = {{0, 0}, {2, 0}, {1, 0.2}, {2, 2}, {0, 2}}; }),
            "protected_area: must be convex (occluded regions are clipped to it)");
  // The danger index is checked once enabled: nothing set names the missing choices.
  EXPECT_EQ(why([](MonitorConfig& c) { c.danger.enabled = true; }),
            "danger_index.stop_time_s: must be > 0, got 0.000000; "
            "danger_index.hic_duration_s: must be > 0, got 0.000000; "
            "danger_index.human_mass_kg: must be > 0, got 0.000000; "
            "danger_index.stiffness_n_m: must be > 0, got 0.000000; "
            "danger_index.critical_force_n: give exactly one of critical_force_n or body_region; "
            "danger_index.robot_mass_kg: give exactly one of robot_mass_kg or mass_matrix_kg; "
            "danger_index.hic_limit: the critical acceleration a_c must be > 0");
}

TEST(MonitorConfig, ModeNamesAreSpelledOnce) {
  EXPECT_EQ(kSeparationModeNames.joined("|"), "static|dynamic|directional");
  for (const auto m : {SeparationMode::kStatic, SeparationMode::kDynamic, SeparationMode::kDirectional})
    EXPECT_EQ(parse_mode(to_string(m)), m);
  EXPECT_FALSE(parse_mode("Static"));
  EXPECT_STREQ(to_string(OcclusionPolicy::kStop), "stop");
}

TEST(MonitorConfig, TheSchemaComesFromTheTable) {
  const std::string md = monitor_config_table()->markdown();
  EXPECT_NE(md.find("| `mode` | one of `static`, `dynamic`, `directional` | required |  |"), std::string::npos) << md;
  EXPECT_NE(md.find("| `timeouts.tracks_s` | number | required | > 0 | TRACKS stale after this age |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| `danger_index.body_region` | one of `head`, `hand`, `arm`, `back`, `maxilla`, `standard` | "
                    "exactly one of `critical_force_n`, `body_region` |"),
            std::string::npos)
      << md;
}

}  // namespace
}  // namespace ssm::core
