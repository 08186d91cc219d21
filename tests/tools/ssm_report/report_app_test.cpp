// ssm_report end to end on a synthetic log with known answers (synthetic_log.hpp):
// runs the real binary, reads report.json back, checks the exit code and the plots.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tools/synthetic_log.hpp"

namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("ssm_report_test_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

nlohmann::json load(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

int run(const std::string& args) {
  const int rc = std::system((std::string(SSM_REPORT_BIN) + " " + args + " --log-level warn").c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

TEST(ReportApp, TwoApproachesOneStoppedOneNot) {
  const fs::path dir = scratch("two");
  ssm::test::write_synthetic_trial((dir / "trial.lcm").string());
  // Tolerance 0.02: braking speeds 0.95, ... are not "full speed".
  ASSERT_EQ(run((dir / "trial.lcm").string() + " --out " + (dir / "out").string() +
                " --full-speed-tolerance 0.02"),
            1);  // one event failed
  nlohmann::json r = load(dir / "out" / "report.json");
  ASSERT_EQ(r["events"].size(), 2u);

  // Times are from the log's first event, the junk 1 s before the trial.
  nlohmann::json& e1 = r["events"][0];
  EXPECT_NEAR(e1["t_start_s"].get<double>(), 1.0 + 3.00, 1e-6);  // d < S = 2.502 from sample 300
  EXPECT_NEAR(e1["t_end_s"].get<double>(), 1.0 + 9.10, 1e-6);    // d > 2.552 from sample 911
  EXPECT_NEAR(e1["min_distance_m"].get<double>(), 1.0, 1e-6);
  EXPECT_NEAR(e1["contact_threshold_m"].get<double>(), 1.15, 1e-9);
  EXPECT_NEAR(e1["pause_threshold_m"].get<double>(), 2.502, 1e-9);
  EXPECT_NEAR(e1["stop_issued_s"].get<double>(), 1.0 + 5.0, 1e-6);
  EXPECT_NEAR(e1["stopping_time_s"].get<double>(), 0.30, 1e-6);
  EXPECT_NEAR(e1["stopping_distance_m"].get<double>(), 0.20, 1e-6);
  EXPECT_NEAR(e1["speed_at_contact_threshold_m_s"].get<double>(), 0.0, 1e-9);
  EXPECT_TRUE(e1["stopped_before_contact"].get<bool>());

  nlohmann::json& e2 = r["events"][1];
  EXPECT_NEAR(e2["t_start_s"].get<double>(), 1.0 + 12.80, 1e-6);  // d < S = 2.602 from 1280
  EXPECT_NEAR(e2["t_end_s"].get<double>(), 1.0 + 19.30, 1e-6);    // d > 2.652 from 1931
  EXPECT_NEAR(e2["pause_threshold_m"].get<double>(), 2.602, 1e-9);
  EXPECT_TRUE(e2["stop_issued_s"].is_null());
  EXPECT_TRUE(e2["stopping_time_s"].is_null());
  EXPECT_NEAR(e2["speed_at_contact_threshold_m_s"].get<double>(), 1.0, 1e-9);
  EXPECT_FALSE(e2["stopped_before_contact"].get<bool>());

  nlohmann::json& s = r["summary"];
  EXPECT_EQ(s["events"].get<int>(), 2);
  EXPECT_EQ(s["failures"].get<int>(), 1);
  EXPECT_NEAR(s["robot_travel_m"].get<double>(), 5.2 + 14.5, 1e-6);
  // Samples 0..510 and 850..2299 at 1 m/s, 0.01 s each.
  EXPECT_NEAR(s["time_at_full_speed_s"].get<double>(), 5.11 + 14.50, 1e-6);
  EXPECT_NEAR(s["min_distance_m"].get<double>(), 1.0, 1e-6);
  EXPECT_EQ(s["truth_samples"].get<int>(), 2301);
  EXPECT_EQ(s["decode_errors"].get<int>(), 1);
  EXPECT_EQ(s["stops_issued"].get<int>(), 1);

  for (const char* png : {"trial.png", "event_1.png", "event_2.png"})
    EXPECT_GT(fs::file_size(dir / "out" / png), 10'000u) << png;
  EXPECT_FALSE(fs::exists(dir / "out" / "event_3.png"));
  fs::remove_all(dir);
}

TEST(ReportApp, AllStoppedExitsZero) {
  const fs::path dir = scratch("one");
  ssm::test::write_synthetic_trial((dir / "trial.lcm").string(), 1000);  // the first approach only
  EXPECT_EQ(run((dir / "trial.lcm").string() + " --out " + (dir / "out").string() + " --no-plots"), 0);
  nlohmann::json r = load(dir / "out" / "report.json");
  EXPECT_EQ(r["summary"]["events"].get<int>(), 1);
  EXPECT_EQ(r["summary"]["failures"].get<int>(), 0);
  EXPECT_FALSE(fs::exists(dir / "out" / "trial.png"));
  fs::remove_all(dir);
}

TEST(ReportApp, FixedApproachDistance) {
  const fs::path dir = scratch("fixed");
  ssm::test::write_synthetic_trial((dir / "trial.lcm").string(), 1000);
  EXPECT_EQ(run((dir / "trial.lcm").string() + " --out " + (dir / "out").string() +
                " --no-plots --approach-m 1.995"),
            0);
  nlohmann::json r = load(dir / "out" / "report.json");
  EXPECT_NEAR(r["events"][0]["t_start_s"].get<double>(), 1.0 + 4.02, 1e-6);
  fs::remove_all(dir);
}

TEST(ReportApp, UnreadableInputIsAnError) {
  const fs::path dir = scratch("bad");
  EXPECT_EQ(run((dir / "missing.lcm").string() + " --out " + (dir / "out").string()), 2);
  {
    lcm::LogFile log((dir / "empty.lcm").string(), "w");
    ssm::test::write_raw(log, "GROUND_TRUTH", ssm::test::kT0, "garbage");
  }
  EXPECT_EQ(run((dir / "empty.lcm").string() + " --out " + (dir / "out").string()), 2);
  fs::remove_all(dir);
}

}  // namespace
