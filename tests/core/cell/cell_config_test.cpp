#include "ssm/core/cell/cell_config.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "ssm/core/cell/scan_points.hpp"

namespace ssm::core {
namespace {

TEST(CellConfig, ReferenceCellHasTheSpecGeometry) {
  const CellConfig cell = load_cell_file(SSM_SOURCE_DIR "/config/cells/nist_testbed.yaml");
  ASSERT_EQ(cell.scanners.size(), 2u);
  const ScannerConfig* left = cell.find_scanner("left");
  const ScannerConfig* right = cell.find_scanner("right");
  ASSERT_NE(left, nullptr);
  ASSERT_NE(right, nullptr);
  EXPECT_DOUBLE_EQ(left->pose.x_m, -2.3);
  EXPECT_DOUBLE_EQ(right->pose.x_m, 2.3);
  EXPECT_NEAR(right->pose.yaw_rad, std::numbers::pi, 1e-12);
  EXPECT_EQ(left->beam_count(), 1081);  // 270 deg / 0.25 deg + 1
  EXPECT_NEAR(left->angle_min_rad(), -deg_to_rad(135.0), 1e-12);
  EXPECT_NEAR(left->bearing_rad(1080), deg_to_rad(135.0), 1e-9);
  EXPECT_DOUBLE_EQ(left->rate_hz, 25.0);
  EXPECT_DOUBLE_EQ(left->noise_m, 0.01);
  EXPECT_DOUBLE_EQ(left->latency_s, 0.2);
  ASSERT_EQ(cell.circles.size(), 6u);  // two columns and four conveyor legs
  EXPECT_DOUBLE_EQ(cell.circles[0].radius_m, 0.15);
  EXPECT_DOUBLE_EQ(cell.circles[5].centre.y_m, 2.1);
  EXPECT_EQ(cell.protected_area.size(), 4u);
}

TEST(CellConfig, EveryProblemIsListedByKey) {
  config::Errors errors;
  const YAML::Node root = YAML::Load(R"(
cell:
  objects:
    - {type: circle, x: 0, y: 0, r: -1}
    - {type: blob}
  scanners:
    - {id: a, x: 0, y: 0, yaw_deg: 0, fov_deg: 270, resolution_deg: 0.7, rate_hz: 25,
       range_max_m: 20, noise_m: 0.01, port: 2111}
    - {id: a, x: 0, yaw_deg: 0, fov_deg: 270, resolution_deg: 0.25, rate_hz: 25,
       range_max_m: 20, noise_m: 0.01, port: 2111, colour: red}
)");
  config::Reader top(root, "", errors);
  read_cell(top.child("cell"));
  const std::string all = errors.to_string();
  EXPECT_NE(all.find("cell.objects[0].r: must be > 0"), std::string::npos) << all;
  EXPECT_NE(all.find("cell.objects[1].type: must be one of circle|segment"), std::string::npos) << all;
  EXPECT_NE(all.find("cell.scanners[0].resolution_deg: must divide"), std::string::npos) << all;
  EXPECT_NE(all.find("cell.scanners[1].y: missing"), std::string::npos) << all;
  EXPECT_NE(all.find("cell.scanners[1].colour: unknown key"), std::string::npos) << all;
  EXPECT_NE(all.find("cell.scanners[1].id: duplicate"), std::string::npos) << all;
  EXPECT_NE(all.find("cell.scanners[1].port: duplicate"), std::string::npos) << all;
}

TEST(CellConfig, CellSectionMayNameACellFile) {
  config::Errors errors;
  const YAML::Node root = YAML::Load("cell: ../cells/nist_testbed.yaml\n");
  config::Reader top(root, "", errors);
  const CellConfig cell =
      read_cell_section(top, SSM_SOURCE_DIR "/config/robots/any_file.yaml");
  EXPECT_TRUE(errors.empty()) << errors.to_string();
  EXPECT_EQ(cell.name, "nist_testbed");
  EXPECT_EQ(cell.scanners.size(), 2u);
}

TEST(CellConfig, StartAndEndGiveAnAsymmetricRange) {
  config::Errors errors;
  const YAML::Node root = YAML::Load(R"(
scanners:
  - {id: a, x: 0, y: 0, yaw_deg: 90, start_deg: -30, end_deg: 60, resolution_deg: 0.5, rate_hz: 10,
     range_max_m: 5, noise_m: 0, port: 3000}
)");
  const CellConfig cell = read_cell(config::Reader(root, "cell", errors));
  ASSERT_TRUE(errors.empty()) << errors.to_string();
  const ScannerConfig& s = cell.scanners[0];
  EXPECT_EQ(s.beam_count(), 181);  // 90 deg / 0.5 deg + 1
  EXPECT_NEAR(s.angle_min_rad(), deg_to_rad(-30.0), 1e-12);
  EXPECT_NEAR(s.bearing_rad(180), deg_to_rad(60.0), 1e-12);
  EXPECT_NEAR(s.fov_rad, deg_to_rad(90.0), 1e-12);
  // Beams and the FOV test follow the range: scanner-frame bearing 50 deg
  // (robot frame 140 deg) is beam 160; -40 deg is outside.
  const ScanProjector proj(s);
  EXPECT_EQ(proj.beam_towards(polar_to_point(s.pose, deg_to_rad(50.0), 2.0)), 160);
  EXPECT_EQ(proj.beam_towards(polar_to_point(s.pose, deg_to_rad(-40.0), 2.0)), -1);
}

TEST(CellConfig, TheRangeIsFovOrStartAndEndNamedByKey) {
  config::Errors errors;
  const YAML::Node root = YAML::Load(R"(
scanners:
  - {id: a, x: 0, y: 0, yaw_deg: 0, fov_deg: 90, start_deg: -30, end_deg: 60, resolution_deg: 0.5,
     rate_hz: 10, range_max_m: 5, noise_m: 0, port: 3000}
  - {id: b, x: 0, y: 0, yaw_deg: 0, resolution_deg: 0.5, rate_hz: 10, range_max_m: 5, noise_m: 0, port: 3001}
  - {id: c, x: 0, y: 0, yaw_deg: 0, start_deg: -30, resolution_deg: 0.5, rate_hz: 10, range_max_m: 5,
     noise_m: 0, port: 3002}
  - {id: d, x: 0, y: 0, yaw_deg: 0, start_deg: 10, end_deg: 5, resolution_deg: 0.5, rate_hz: 10,
     range_max_m: 5, noise_m: 0, port: 3003}
  - {id: e, x: 0, y: 0, yaw_deg: 0, start_deg: -30, end_deg: 60.2, resolution_deg: 0.5, rate_hz: 10,
     range_max_m: 5, noise_m: 0, port: 3004}
)");
  read_cell(config::Reader(root, "cell", errors));
  const std::string all = errors.to_string();
  EXPECT_NE(all.find("cell.scanners[0].start_deg: give either fov_deg or start_deg + end_deg, not both"),
            std::string::npos) << all;
  EXPECT_NE(all.find("cell.scanners[1].fov_deg: missing (give fov_deg, or start_deg and end_deg)"),
            std::string::npos) << all;
  EXPECT_NE(all.find("cell.scanners[2].end_deg: missing"), std::string::npos) << all;
  EXPECT_NE(all.find("cell.scanners[3].end_deg: must be 1..360 deg after start_deg"), std::string::npos) << all;
  EXPECT_NE(all.find("cell.scanners[4].resolution_deg: must divide end_deg - start_deg"), std::string::npos) << all;
  EXPECT_EQ(errors.size(), 5u) << all;
}

TEST(CellConfig, DefaultProtectedAreaBoundsTheScannerRanges) {
  config::Errors errors;
  const YAML::Node root = YAML::Load(R"(
scanners:
  - {id: a, x: 1, y: 2, yaw_deg: 0, fov_deg: 180, resolution_deg: 0.5, rate_hz: 10,
     range_max_m: 5, noise_m: 0, port: 3000}
)");
  const CellConfig cell = read_cell(config::Reader(root, "cell", errors));
  EXPECT_TRUE(errors.empty()) << errors.to_string();
  ASSERT_EQ(cell.protected_area.size(), 4u);
  EXPECT_DOUBLE_EQ(cell.protected_area[0].x_m, -4.0);
  EXPECT_DOUBLE_EQ(cell.protected_area[2].y_m, 7.0);
}

}  // namespace
}  // namespace ssm::core
