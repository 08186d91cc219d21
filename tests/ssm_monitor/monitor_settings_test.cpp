// The ssm_monitor configuration: the shipped NIST file loads; problems are
// listed by key path; the README's schema is the one the tables generate.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string_view>
#include <utility>

#include "ssm_monitor/monitor_settings.hpp"

namespace ssm::monitor {
namespace {

const std::filesystem::path kSource = SSM_SOURCE_DIR;
const std::filesystem::path kNist = kSource / "config/ssm_monitor/nist.yaml";

TEST(MonitorSettings, ShippedNistConfigLoads) {
  const MonitorSettings s = load_monitor_settings(kNist);
  EXPECT_DOUBLE_EQ(s.decision.t_r_s, 0.41);
  EXPECT_DOUBLE_EQ(s.decision.a_m_s2, 5.0);
  EXPECT_DOUBLE_EQ(s.decision.c_h_m, 0.9);
  EXPECT_DOUBLE_EQ(s.decision.c_r_m, 0.25);
  EXPECT_EQ(s.decision.occlusion_policy, core::OcclusionPolicy::kSlow);
  EXPECT_EQ(s.sender, "ssm_monitor");
  EXPECT_EQ(s.heartbeat_period_us(), 50'000);
  EXPECT_EQ(s.decision_period_us(), 10'000);
  // auth's window reaches every input.
  EXPECT_EQ(s.tracks_auth.max_age_us, 2'000'000);
  EXPECT_EQ(s.robot_auth.max_future_us, 200'000);
  EXPECT_EQ(s.occlusion_auth.max_clock_skew_us, 50'000);
  EXPECT_EQ(s.tracks_auth.skew_window_us, 2'000'000);  // the default
  EXPECT_EQ(s.robot_auth.sender, "robot_bridge");
  EXPECT_EQ(s.channels.tracks, "TRACKS");
  EXPECT_EQ(s.key_file.filename(), "demo_cell.key");
  EXPECT_NE(s.key, core::AuthKey{});
  EXPECT_TRUE(core::validate(s.decision).empty());
}

std::string nist_text() {
  std::ifstream in(kNist);
  return {std::istreambuf_iterator<char>(in), {}};
}

// The shipped file's text with each `from` replaced by its `to` (each must be in it).
std::string nist_with(std::initializer_list<std::pair<std::string_view, std::string_view>> edits) {
  std::string text = nist_text();
  for (const auto& [from, to] : edits) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  return text;
}

std::string problems_of(const std::string& yaml, const std::filesystem::path& file = kNist) {
  try {
    read_monitor_settings(YAML::Load(yaml), file);
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(MonitorSettings, ProblemsAreListedByKeyPath) {
  ASSERT_EQ(problems_of(nist_text()), "");
  // A typo, a negative value, a missing key file and a bad heartbeat at once.
  const std::string why = problems_of(nist_with({{"hold_time_s: 1.0", "hold_tme_s: 1.0"},
                                                 {"a_m_s2: 5.0", "a_m_s2: -5.0"},
                                                 {"../keys/demo_cell.key", "../keys/missing.key"},
                                                 {"heartbeat_hz: 20", "heartbeat_hz: 2"}}));
  EXPECT_NE(why.find("ssm_monitor.hold_tme_s: unknown key"), std::string::npos) << why;
  EXPECT_NE(why.find("ssm_monitor.hold_time_s"), std::string::npos) << why;
  EXPECT_NE(why.find("ssm_monitor.a_m_s2"), std::string::npos) << why;
  EXPECT_NE(why.find("ssm_monitor.key_file"), std::string::npos) << why;
  EXPECT_NE(why.find("ssm_monitor.heartbeat_hz"), std::string::npos) << why;
}

TEST(MonitorSettings, ProtectedAreaMustBeConvex) {
  const std::string why =
      problems_of(nist_with({{"protected_area: [[-2.25, -4.5], [2.25, -4.5], [2.25, 4.5], [-2.25, 4.5]]",
                              "protected_area: [[-2.25, -4.5], [2.25, -4.5], [0.0, 0.0], [2.25, 4.5], [-2.25, 4.5]]"}}));
  EXPECT_NE(why.find("ssm_monitor.protected_area: must be convex"), std::string::npos) << why;
}

// The process keys' problems by key path, with the decision's in the same mapping.
TEST(MonitorSettings, ProcessKeysAreCheckedByTheirTables) {
  const std::string why = problems_of(nist_with({{"health_rate_hz: 2", "health_rate_hz: 20"},
                                                 {"max_age_s: 2.0", "max_age_s: 0.0"},
                                                 {"command: SSM_COMMAND", "command: ''"},
                                                 {"    occlusion: {sender", "    # occlusion: {sender"}}));
  EXPECT_NE(why.find("ssm_monitor.health_rate_hz: must be in [1.000000, 10.000000], got 20.000000"),
            std::string::npos)
      << why;
  EXPECT_NE(why.find("ssm_monitor.auth.max_age_s: must be in [0.010000, 3600.000000], got 0.000000"),
            std::string::npos)
      << why;
  EXPECT_NE(why.find("ssm_monitor.channels.command: must not be empty"), std::string::npos) << why;
  // Occlusion policy `slow` needs the occlusion input.
  EXPECT_NE(why.find("ssm_monitor.inputs.occlusion: missing (required section)"), std::string::npos) << why;
  // ... `ignore` does not.
  const std::string ignore =
      nist_with({{"    occlusion: {sender", "    # occlusion: {sender"}, {"policy: slow", "policy: ignore"}});
  EXPECT_EQ(problems_of(ignore), "");
}

// ssm_monitor/README.md holds the schema the tables generate (ssm_monitor
// --print-schema): rebuild it from there when this fails.
TEST(MonitorSettings, TheReadmeSchemaIsTheGeneratedOne) {
  std::ifstream in(kSource / "ssm_monitor/README.md");
  const std::string readme((std::istreambuf_iterator<char>(in)), {});
  const std::string begin = "<!-- BEGIN ssm_monitor --print-schema -->\n", end = "<!-- END ssm_monitor --print-schema -->";
  const auto b = readme.find(begin), e = readme.find(end);
  ASSERT_NE(b, std::string::npos);
  ASSERT_NE(e, std::string::npos);
  EXPECT_EQ(readme.substr(b + begin.size(), e - b - begin.size()), monitor_settings_schema());
}

TEST(MonitorSettings, MissingFileIsAClearError) {
  try {
    load_monitor_settings("/nonexistent/monitor.yaml");
    FAIL();
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/monitor.yaml"), std::string::npos);
  }
}

}  // namespace
}  // namespace ssm::monitor
