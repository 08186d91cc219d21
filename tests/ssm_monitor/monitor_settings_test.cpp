// The ssm_monitor configuration: the shipped NIST file loads; problems are
// listed by key path.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "ssm_monitor/monitor_settings.hpp"

namespace ssm::monitor {
namespace {

const std::filesystem::path kSource = SSM_SOURCE_DIR;

TEST(MonitorSettings, ShippedNistConfigLoads) {
  const MonitorSettings s = load_monitor_settings(kSource / "config/ssm_monitor/nist.yaml");
  EXPECT_DOUBLE_EQ(s.decision.t_r_s, 0.41);
  EXPECT_DOUBLE_EQ(s.decision.a_m_s2, 5.0);
  EXPECT_DOUBLE_EQ(s.decision.c_h_m, 0.9);
  EXPECT_DOUBLE_EQ(s.decision.c_r_m, 0.25);
  EXPECT_EQ(s.decision.occlusion_policy, core::OcclusionPolicy::kSlow);
  EXPECT_EQ(s.sender, "ssm_monitor");
  EXPECT_EQ(s.heartbeat_period_us, 50'000);
  EXPECT_EQ(s.channels.tracks, "TRACKS");
  EXPECT_EQ(s.key_file.filename(), "demo_cell.key");
  EXPECT_NE(s.key, core::AuthKey{});
  EXPECT_TRUE(core::validate(s.decision).empty());
}

std::string problems_of(const std::string& yaml, const std::filesystem::path& file) {
  try {
    read_monitor_settings(YAML::Load(yaml), file);
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(MonitorSettings, ProblemsAreListedByKeyPath) {
  std::string text;
  {
    std::ifstream in(kSource / "config/ssm_monitor/nist.yaml");
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  const auto file = kSource / "config/ssm_monitor/nist.yaml";
  ASSERT_EQ(problems_of(text, file), "");
  // A typo, a negative value, a missing key file and a bad heartbeat at once.
  std::string bad = text;
  bad.replace(bad.find("hold_time_s: 1.0"), 16, "hold_tme_s: 1.0");
  bad.replace(bad.find("a_m_s2: 5.0"), 11, "a_m_s2: -5.0");
  bad.replace(bad.find("../keys/demo_cell.key"), 21, "../keys/missing.key");
  bad.replace(bad.find("heartbeat_hz: 20"), 16, "heartbeat_hz: 2");
  const std::string why = problems_of(bad, file);
  EXPECT_NE(why.find("ssm_monitor.hold_tme_s: unknown key"), std::string::npos) << why;
  EXPECT_NE(why.find("ssm_monitor.hold_time_s"), std::string::npos) << why;
  EXPECT_NE(why.find("ssm_monitor.a_m_s2"), std::string::npos) << why;
  EXPECT_NE(why.find("ssm_monitor.key_file"), std::string::npos) << why;
  EXPECT_NE(why.find("ssm_monitor.heartbeat_hz"), std::string::npos) << why;
}

TEST(MonitorSettings, ProtectedAreaMustBeConvex) {
  std::string text;
  {
    std::ifstream in(kSource / "config/ssm_monitor/nist.yaml");
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  const auto file = kSource / "config/ssm_monitor/nist.yaml";
  const std::string area = "protected_area: [[-2.25, -4.5], [2.25, -4.5], [2.25, 4.5], [-2.25, 4.5]]";
  ASSERT_NE(text.find(area), std::string::npos);
  std::string dented = text;
  dented.replace(dented.find(area), area.size(),
                 "protected_area: [[-2.25, -4.5], [2.25, -4.5], [0.0, 0.0], [2.25, 4.5], [-2.25, 4.5]]");
  const std::string why = problems_of(dented, file);
  EXPECT_NE(why.find("ssm_monitor.protected_area: must be convex"), std::string::npos) << why;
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
