// Calibration: ICP of two scanners' backgrounds in a walled room (recovering a
// perturbed pose; rejecting a guess far off) and the tracker-to-robot fit from CSV.
#include "calibrate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "ssm/core/sim/scan_synth.hpp"

namespace {

using namespace ssm;

core::CellConfig room() {
  core::CellConfig c;
  c.name = "room";
  // An L-shaped room with a pillar and a box: no symmetry for ICP to slide along.
  c.segments = {{{-4, -3}, {5, -3}}, {{5, -3}, {5, 1}}, {{5, 1}, {2, 3}}, {{2, 3}, {-4, 3}},
                {{-4, 3}, {-4, -3}}, {{0.5, 1.0}, {1.2, 1.0}}, {{1.2, 1.0}, {1.2, 1.6}}};
  c.circles = {{{-1.0, -1.5}, 0.2}, {{2.5, -0.5}, 0.15}};
  for (int i = 0; i < 2; ++i) {
    core::ScannerConfig s;
    s.id = i == 0 ? "left" : "right";
    s.pose = i == 0 ? core::Pose2{-2.3, 0.0, 0.0} : core::Pose2{2.3, 0.2, core::deg_to_rad(180)};
    s.fov_rad = core::deg_to_rad(270);
    s.resolution_rad = core::deg_to_rad(0.25);
    s.rate_hz = 25;
    s.range_max_m = 20;
    c.scanners.push_back(s);
  }
  c.protected_area = {{-4, -3}, {5, -3}, {5, 3}, {-4, 3}};
  return c;
}

core::Background background_of(const core::CellConfig& cell) {
  core::BackgroundRecorder rec(cell);
  for (const auto& s : cell.scanners) rec.add(core::synth_scan(s, core::cell_scene(cell), 0));
  return rec.result();
}

TEST(CalibrateScanners, RecoversAPerturbedPose) {
  const auto cell = room();
  const auto bg = background_of(cell);
  const core::Pose2 truth = cell.scanners[1].pose;
  const core::Pose2 guess{truth.x_m + 0.10, truth.y_m - 0.06, truth.yaw_rad + core::deg_to_rad(3.0)};
  const auto c = tools::calibrate_scanners(bg, "right", bg, "left", guess, core::IcpParams{});
  EXPECT_TRUE(c.icp.ok) << c.icp.problem;
  EXPECT_NEAR(c.icp.pose.x_m, truth.x_m, 0.01);
  EXPECT_NEAR(c.icp.pose.y_m, truth.y_m, 0.01);
  EXPECT_NEAR(core::rad_to_deg(core::wrap_angle(c.icp.pose.yaw_rad - truth.yaw_rad)), 0.0, 0.3);
  // Point-to-point residual of two different samplings of the same walls:
  // beams 0.25 deg apart are ~2-4 cm apart at 5-9 m, so the nearest target
  // point is up to ~1-2 cm away even at the true pose.
  EXPECT_LT(c.icp.rms_m, 0.02);
  EXPECT_NEAR(c.moved_m, std::hypot(0.10, 0.06), 0.015);
  const std::string text = tools::format_scanner_calibration(c, "right", "left");
  EXPECT_NE(text.find("verdict:  OK"), std::string::npos) << text;
}

TEST(CalibrateScanners, AGuessFarOffIsReportedNotAccepted) {
  const auto cell = room();
  const auto bg = background_of(cell);
  const core::Pose2 truth = cell.scanners[1].pose;
  const core::Pose2 far{truth.x_m - 2.0, truth.y_m + 1.5, truth.yaw_rad + core::deg_to_rad(60.0)};
  const auto c = tools::calibrate_scanners(bg, "right", bg, "left", far, core::IcpParams{});
  EXPECT_FALSE(c.icp.ok);
  EXPECT_NE(c.icp.problem.find("initial guess"), std::string::npos) << c.icp.problem;
  EXPECT_NE(tools::format_scanner_calibration(c, "right", "left").find("REJECTED"), std::string::npos);
}

TEST(CalibrateScanners, UnknownScannerIdThrows) {
  const auto bg = background_of(room());
  EXPECT_THROW(tools::calibrate_scanners(bg, "middle", bg, "left", {}, {}), std::invalid_argument);
}

std::filesystem::path write_csv(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() / (name + std::to_string(getpid()) + ".csv");
  std::ofstream(p) << text;
  return p;
}

// Robot = rotate 90 deg, then shift by (1, 2): (x, y) -> (1 - y, 2 + x).
TEST(CalibrateRobot, ExactPairsGiveTheTransformAndZeroResiduals) {
  const auto csv = write_csv("pairs_ok", "# tube in gripper\ntracker_x_m,tracker_y_m,robot_x_m,robot_y_m\n"
                                         "0,0,1,2\n1,0,1,3\n0,1,0,2\n\n2,2,-1,4\n");
  const auto pp = tools::read_point_pairs(csv);
  ASSERT_EQ(pp.tracker.size(), 4u);
  const auto fit = core::fit_rigid_2d(pp.tracker, pp.robot);
  EXPECT_NEAR(fit.transform.x_m, 1.0, 1e-9);
  EXPECT_NEAR(fit.transform.y_m, 2.0, 1e-9);
  EXPECT_NEAR(core::rad_to_deg(fit.transform.yaw_rad), 90.0, 1e-7);
  ASSERT_EQ(fit.residuals_m.size(), 4u);
  for (double r : fit.residuals_m) EXPECT_NEAR(r, 0.0, 1e-9);
  EXPECT_NE(tools::format_rigid_fit(fit, pp).find("rms 0.0000 m"), std::string::npos);
  std::filesystem::remove(csv);
}

// One mismeasured pair shows in its own residual: identity transform with
// points (0,0),(2,0),(0,2) exact and (2,2) measured 0.4 m off in x.
// Least squares spreads it; the bad pair keeps the largest residual.
TEST(CalibrateRobot, AMismeasuredPairHasTheLargestResidual) {
  const auto csv = write_csv("pairs_bad", "tracker_x_m,tracker_y_m,robot_x_m,robot_y_m\n"
                                          "0,0,0,0\n2,0,2,0\n0,2,0,2\n2,2,2.4,2\n");
  const auto pp = tools::read_point_pairs(csv);
  const auto fit = core::fit_rigid_2d(pp.tracker, pp.robot);
  EXPECT_GT(fit.residuals_m[3], fit.residuals_m[0]);
  EXPECT_GT(fit.residuals_m[3], fit.residuals_m[1]);
  EXPECT_GT(fit.residuals_m[3], fit.residuals_m[2]);
  EXPECT_NEAR(fit.max_m, fit.residuals_m[3], 1e-12);
  EXPECT_GT(fit.max_m, 0.1);
  std::filesystem::remove(csv);
}

TEST(CalibrateRobot, BadCsvNamesFileAndLine) {
  const auto a = write_csv("pairs_h", "x,y\n0,0,1,1\n");
  EXPECT_THROW(tools::read_point_pairs(a), std::runtime_error);
  const auto b = write_csv("pairs_n", "tracker_x_m,tracker_y_m,robot_x_m,robot_y_m\n0,0,1,oops\n");
  try {
    tools::read_point_pairs(b);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(":2: not a number: 'oops'"), std::string::npos) << e.what();
  }
  const auto c = write_csv("pairs_2", "tracker_x_m,tracker_y_m,robot_x_m,robot_y_m\n0,0,1,1\n1,1,2,2\n");
  const auto pp = tools::read_point_pairs(c);
  EXPECT_THROW(core::fit_rigid_2d(pp.tracker, pp.robot), std::invalid_argument);   // < 3 pairs
  for (const auto& p : {a, b, c}) std::filesystem::remove(p);
}

}  // namespace
