#include "ssm/core/sim/scenario.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>

namespace ssm::core {
namespace {

namespace fs = std::filesystem;
const fs::path kSource = SSM_SOURCE_DIR;

// Writes `text` as a scenario next to the shipped ones (so ../robots resolves).
struct TempScenario {
  fs::path path;
  explicit TempScenario(const std::string& text) {
    path = kSource / "config/scenarios" / ("_tmp_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                                           "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".yaml");
    std::ofstream(path) << text;
  }
  ~TempScenario() { fs::remove(path); }
};

const char* kGood = R"(
name: t
duration_s: 10
seed: 3
cell: ../cells/nist_testbed.yaml
robot:
  model: ../robots/rail7.yaml
  program: {type: shuttle, from: [-1.0, 0.0], to: [1.0, 0.0], speed_m_s: 0.5}
  reaction_s: 0.113
  decel_m_s2: 5.0
  port: 30002
humans:
  - {id: 1, kind: walker, leg_radius_m: 0.06, leg_spacing_m: 0.3, path: [{t: 0, x: 0, y: 4}, {t: 2, x: 0, y: 2}]}
trial: {mode: static}
)";

std::vector<std::string> error_keys(const std::string& text) {
  TempScenario s(text);
  try {
    load_scenario(s.path);
  } catch (const config::ConfigError& e) {
    std::vector<std::string> keys;
    for (const auto& p : e.errors().problems()) keys.push_back(p.key + ": " + p.what);
    return keys;
  }
  return {};
}

bool has_key(const std::vector<std::string>& errors, const std::string& key) {
  for (const auto& e : errors)
    if (e.rfind(key + ":", 0) == 0) return true;
  return false;
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto p = s.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  if (p != std::string::npos) s.replace(p, from.size(), to);
  return s;
}

TEST(Scenario, LoadsWithDefaults) {
  TempScenario f(kGood);
  const Scenario s = load_scenario(f.path);
  EXPECT_EQ(s.name, "t");
  EXPECT_EQ(s.seed, 3u);
  EXPECT_EQ(s.cell.scanners.size(), 2u);
  EXPECT_EQ(s.robot.model.dof(), 7);
  EXPECT_DOUBLE_EQ(s.robot.dynamics.accel_m_s2, 5.0);  // defaults to decel
  EXPECT_DOUBLE_EQ(s.robot.watchdog_s, 0.2);
  EXPECT_DOUBLE_EQ(s.robot.contact_threshold_m, 1.15);
  EXPECT_DOUBLE_EQ(s.robot.program.speed_m_s, 0.5);
  ASSERT_EQ(s.humans.size(), 1u);
  EXPECT_EQ(s.humans[0].kind, HumanKind::kWalker);
  EXPECT_EQ(s.humans[0].path.size(), 2u);
}

TEST(Scenario, ErrorsAreReportedByKey) {
  EXPECT_TRUE(error_keys(kGood).empty());
  EXPECT_TRUE(has_key(error_keys(replace(kGood, "seed: 3", "sead: 3")), "sead"));
  EXPECT_TRUE(has_key(error_keys(replace(kGood, "seed: 3", "sead: 3")), "seed"));
  EXPECT_TRUE(has_key(error_keys(replace(kGood, "  reaction_s: 0.113\n", "")), "robot.reaction_s"));
  EXPECT_TRUE(has_key(error_keys(replace(kGood, "decel_m_s2: 5.0", "decel_m_s2: -1")), "robot.decel_m_s2"));
  EXPECT_TRUE(has_key(error_keys(replace(kGood, "type: shuttle", "type: circle")), "robot.program.type"));
  EXPECT_TRUE(has_key(error_keys(replace(kGood, "to: [1.0, 0.0]", "to: [1.0, 0.5]")), "robot.program.to"));
  EXPECT_TRUE(has_key(error_keys(replace(kGood, "to: [1.0, 0.0]", "to: [9.0, 0.0]")), "robot.program.from"));
  EXPECT_TRUE(has_key(error_keys(replace(kGood, "from: [-1.0, 0.0]", "from: [-1.0]")), "robot.program.from"));
  EXPECT_TRUE(has_key(error_keys(replace(kGood, "port: 30002", "port: 2111")), "robot.port"));
  EXPECT_TRUE(has_key(error_keys(replace(kGood, "rail7.yaml", "nope.yaml")), "robot.model"));
  EXPECT_TRUE(has_key(error_keys(replace(kGood, "kind: walker", "kind: robot")), "humans[0].kind"));
  EXPECT_TRUE(has_key(error_keys(replace(kGood, "{t: 2, x: 0", "{t: 0, x: 0")), "humans[0].path[1].t"));
  EXPECT_TRUE(has_key(error_keys(replace(kGood, "leg_spacing_m: 0.3", "leg_spacing_m: 0.1")), "humans[0].leg_spacing_m"));
  EXPECT_TRUE(has_key(error_keys(replace(kGood, "y: 2}]}", "y: 2, z: 1}]}")), "humans[0].path[1].z"));
  EXPECT_TRUE(has_key(error_keys(replace(kGood, "trial: {mode: static}", "trial: 3")), "trial"));
  // Several problems at once are all listed.
  EXPECT_EQ(error_keys(replace(replace(kGood, "duration_s: 10", "duration_s: 0"), "kind: walker", "kind: x")).size(), 2u);
}

TEST(Scenario, ScannerFaults) {
  const std::string with_fault =
      replace(kGood, "trial: {mode: static}",
              "faults:\n  - {type: unplug_scanner, scanner: left, t_s: 4, duration_s: 2.5}\ntrial: {mode: static}");
  TempScenario f(with_fault);
  const Scenario s = load_scenario(f.path);
  ASSERT_EQ(s.faults.size(), 1u);
  EXPECT_EQ(s.faults[0].scanner_id, "left");
  EXPECT_FALSE(s.faults[0].active_at(3.99));
  EXPECT_TRUE(s.faults[0].active_at(4.0));
  EXPECT_TRUE(s.faults[0].active_at(6.49));
  EXPECT_FALSE(s.faults[0].active_at(6.5));
  EXPECT_TRUE(load_scenario(TempScenario(kGood).path).faults.empty());
  EXPECT_TRUE(has_key(error_keys(replace(with_fault, "scanner: left", "scanner: middle")), "faults[0].scanner"));
  EXPECT_TRUE(has_key(error_keys(replace(with_fault, "unplug_scanner", "melt")), "faults[0].type"));
  EXPECT_TRUE(has_key(error_keys(replace(with_fault, "duration_s: 2.5", "duration_s: 0")), "faults[0].duration_s"));
  EXPECT_TRUE(has_key(error_keys(replace(with_fault, "t_s: 4", "t_s: -1")), "faults[0].t_s"));
  EXPECT_TRUE(has_key(error_keys(replace(with_fault, ", duration_s: 2.5", "")), "faults[0].duration_s"));
}

TEST(Scenario, ScannerUnpluggedAtOverlappingFaults) {
  // left out 4-6.5 s and 6-7 s (overlapping), right out 5-5.5 s.
  const std::vector<ScannerFault> faults{{"left", 4.0, 2.5}, {"right", 5.0, 0.5}, {"left", 6.0, 1.0}};
  EXPECT_FALSE(scanner_unplugged_at(faults, "left", 3.99));
  EXPECT_TRUE(scanner_unplugged_at(faults, "left", 4.0));
  EXPECT_TRUE(scanner_unplugged_at(faults, "left", 6.7));    // only the second fault
  EXPECT_FALSE(scanner_unplugged_at(faults, "left", 7.0));   // plugged back at 6 + 1
  EXPECT_FALSE(scanner_unplugged_at(faults, "right", 4.9));
  EXPECT_TRUE(scanner_unplugged_at(faults, "right", 5.2));
  EXPECT_FALSE(scanner_unplugged_at(faults, "right", 5.5));
  EXPECT_FALSE(scanner_unplugged_at(faults, "middle", 5.2));  // no fault for it
  EXPECT_FALSE(scanner_unplugged_at({}, "left", 5.0));
}

// Field-by-field equality of two cells (names excluded from nothing: all compared).
void expect_same_cell(const CellConfig& a, const CellConfig& b, const std::string& what) {
  SCOPED_TRACE(what);
  EXPECT_EQ(a.name, b.name);
  ASSERT_EQ(a.circles.size(), b.circles.size());
  for (std::size_t i = 0; i < a.circles.size(); ++i) {
    EXPECT_EQ(a.circles[i].centre, b.circles[i].centre);
    EXPECT_EQ(a.circles[i].radius_m, b.circles[i].radius_m);
  }
  ASSERT_EQ(a.segments.size(), b.segments.size());
  for (std::size_t i = 0; i < a.segments.size(); ++i) {
    EXPECT_EQ(a.segments[i].a, b.segments[i].a);
    EXPECT_EQ(a.segments[i].b, b.segments[i].b);
  }
  ASSERT_EQ(a.scanners.size(), b.scanners.size());
  for (std::size_t i = 0; i < a.scanners.size(); ++i) {
    const auto &x = a.scanners[i], &y = b.scanners[i];
    EXPECT_EQ(x.id, y.id);
    EXPECT_EQ(x.pose, y.pose);
    EXPECT_EQ(x.fov_rad, y.fov_rad);
    EXPECT_EQ(x.resolution_rad, y.resolution_rad);
    EXPECT_EQ(x.rate_hz, y.rate_hz);
    EXPECT_EQ(x.range_min_m, y.range_min_m);
    EXPECT_EQ(x.range_max_m, y.range_max_m);
    EXPECT_EQ(x.noise_m, y.noise_m);
    EXPECT_EQ(x.port, y.port);
    EXPECT_EQ(x.latency_s, y.latency_s);
    EXPECT_EQ(x.dropout_prob, y.dropout_prob);
  }
  EXPECT_EQ(a.protected_area, b.protected_area);
}

TEST(Scenario, ShippedScenariosEmbedTheReferenceCell) {
  const CellConfig ref = load_cell_file(kSource / "config/cells/nist_testbed.yaml");
  const auto rail7 = fs::weakly_canonical(kSource / "config/robots/rail7.yaml");
  for (const char* mode : {"static", "dynamic"}) {
    for (const char* speed : {"0.5", "1.0", "2.0"}) {
      const std::string name = std::string("nist_") + mode + "_" + speed;
      const Scenario s = load_scenario(kSource / "config/scenarios" / (name + ".yaml"));
      expect_same_cell(s.cell, ref, name);
      EXPECT_EQ(fs::weakly_canonical(s.robot.model_file), rail7);
      EXPECT_DOUBLE_EQ(s.robot.program.speed_m_s, std::stod(speed));
      EXPECT_EQ(s.robot.program.from, (Point2{-1.0, 0.0}));
      EXPECT_EQ(s.robot.program.to, (Point2{1.0, 0.0}));
      EXPECT_DOUBLE_EQ(s.robot.dynamics.reaction_s, 0.113);
      EXPECT_DOUBLE_EQ(s.robot.dynamics.decel_m_s2, 5.0);
      EXPECT_GE(s.duration_s, 45.0);
      EXPECT_LE(s.duration_s, 60.0);
      ASSERT_EQ(s.humans.size(), 1u);
      EXPECT_EQ(s.humans[0].kind, HumanKind::kMannequin);
      // Pushed from about 4 m towards the path and back, four times.
      int approaches = 0;
      const auto& p = s.humans[0].path;
      for (std::size_t i = 1; i < p.size(); ++i)
        if (p[i].position.y_m < 1.0 && p[i - 1].position.y_m > 3.5) ++approaches;
      EXPECT_EQ(approaches, 4);
    }
  }
  const Scenario t = load_scenario(kSource / "config/scenarios/test_standing.yaml");
  expect_same_cell(t.cell, ref, "test_standing");
  const Scenario f = load_scenario(kSource / "config/scenarios/test_fault_injection.yaml");
  expect_same_cell(f.cell, ref, "test_fault_injection");
  ASSERT_EQ(f.faults.size(), 1u);
  EXPECT_EQ(f.faults[0].scanner_id, "left");
}


const char* kArm = R"(
name: arm
duration_s: 10
seed: 1
cell: ../cells/ur5e_cell.yaml
robot:
  model: ../robots/ur5e.yaml
  controller: ur-rtde
  program:
    type: pick_place
    waypoints_deg: [[-45, -80, 90, -100, -90, 0], [-135, -80, 90, -100, -90, 0]]
    tcp_speed_m_s: 1.0
    joint_speed_deg_s: 180
    joint_accel_deg_s2: 400
    dwell_s: 0.3
  decel_m_s2: 5.0
  rtde_port: 30004
  dashboard_port: 29999
  rate_hz: 500
  remote_control: false
)";

TEST(Scenario, UrRtdeArm) {
  TempScenario f(kArm);
  const Scenario s = load_scenario(f.path);
  EXPECT_EQ(s.robot.controller, RobotController::kUrRtde);
  EXPECT_EQ(s.robot.model.dof(), 6);
  ASSERT_EQ(s.robot.arm.waypoints.size(), 2u);
  EXPECT_NEAR(s.robot.arm.waypoints[1][0], -135.0 * std::numbers::pi / 180.0, 1e-12);
  EXPECT_NEAR(s.robot.arm.joint_speed_rad_s, std::numbers::pi, 1e-12);
  EXPECT_DOUBLE_EQ(s.robot.arm.decel_m_s2, 5.0);
  EXPECT_EQ(s.robot.ur.rtde_port, 30004);
  EXPECT_EQ(s.robot.ur.dashboard_port, 29999);
  EXPECT_DOUBLE_EQ(s.robot.ur.rate_hz, 500.0);
  EXPECT_FALSE(s.robot.ur.remote_control);
  EXPECT_FALSE(s.robot.ur.start_playing);          // default: stopped
  EXPECT_DOUBLE_EQ(s.robot.ur.slider_watchdog_hz, 0.0);  // default: none
  EXPECT_DOUBLE_EQ(s.robot.contact_threshold_m, 1.15);
  // The line controller's keys are not this controller's.
  EXPECT_TRUE(has_key(error_keys(replace(kArm, "  rate_hz: 500\n", "  rate_hz: 500\n  port: 30002\n")), "robot.port"));
  EXPECT_TRUE(has_key(error_keys(replace(kArm, "  rate_hz: 500\n", "")), "robot.rate_hz"));
  EXPECT_TRUE(has_key(error_keys(replace(kArm, "dashboard_port: 29999", "dashboard_port: 30004")), "robot.dashboard_port"));
  EXPECT_TRUE(has_key(error_keys(replace(kArm, "rtde_port: 30004", "rtde_port: 2111")), "robot.rtde_port"));
  EXPECT_TRUE(has_key(error_keys(replace(kArm, "controller: ur-rtde", "controller: kuka")), "robot.controller"));
  EXPECT_TRUE(has_key(error_keys(replace(kArm, "[-135, -80, 90, -100, -90, 0]", "[-135, -80, 90]")),
                      "robot.program.waypoints_deg"));
  EXPECT_TRUE(has_key(error_keys(replace(kArm, "[-135, -80, 90, -100, -90, 0]", "[-135, -80, 200, -100, -90, 0]")),
                      "robot.program.waypoints_deg"));  // the elbow's +-180 deg
  EXPECT_TRUE(has_key(error_keys(replace(kArm, "[-135, -80, 90, -100, -90, 0]", "[a, b]")),
                      "robot.program.waypoints_deg[1]"));
  EXPECT_TRUE(has_key(error_keys(replace(kArm, "tcp_speed_m_s: 1.0", "tcp_speed_m_s: 0")), "robot.program.tcp_speed_m_s"));
  EXPECT_TRUE(has_key(error_keys(replace(kArm, "    dwell_s: 0.3\n", "    dwell_s: 0.3\n    start: later\n")),
                      "robot.program.start"));
}

TEST(Scenario, ShippedUr5eScenarios) {
  const auto ur5e = fs::weakly_canonical(kSource / "config/robots/ur5e.yaml");
  for (const char* name : {"ur5e_front_1.0", "ur5e_front_1.6", "ur5e_side_1.0", "ur5e_side_1.6", "ur5e_reach_1.0"}) {
    const Scenario s = load_scenario(kSource / "config/scenarios" / (std::string(name) + ".yaml"));
    EXPECT_EQ(s.robot.controller, RobotController::kUrRtde) << name;
    EXPECT_EQ(fs::weakly_canonical(s.robot.model_file), ur5e) << name;
    EXPECT_EQ(s.robot.arm.waypoints.size(), 6u) << name;
    EXPECT_EQ(s.cell.name, "ur5e_cell") << name;
    // No slider watchdog: the bridge does not play a program it did not pause,
    // so one watchdog pause (a stalled shared machine) would end the trial's motion.
    EXPECT_DOUBLE_EQ(s.robot.ur.slider_watchdog_hz, 0.0) << name;
    EXPECT_TRUE(s.robot.ur.start_playing) << name;  // the bridge pauses it when it connects
    ASSERT_EQ(s.humans.size(), 1u) << name;
    // The person comes within 1 m of the arm's base three times.
    int approaches = 0;
    const auto& p = s.humans[0].path;
    for (std::size_t i = 1; i < p.size(); ++i)
      if (norm(p[i].position) < 1.0 && norm(p[i - 1].position) > 3.5) ++approaches;
    EXPECT_EQ(approaches, 3) << name;
  }
}

}  // namespace
}  // namespace ssm::core
