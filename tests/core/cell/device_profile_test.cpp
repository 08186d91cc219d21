#include "ssm/core/cell/device_profile.hpp"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <fstream>

#include "ssm/core/cell/cell_config.hpp"

namespace ssm::core {
namespace {

namespace fs = std::filesystem;

// A directory of its own under /tmp, removed afterwards.
class TempTree {
 public:
  TempTree() {
    std::string tmpl = (fs::temp_directory_path() / "ssm_device_profile_XXXXXX").string();
    root_ = ::mkdtemp(tmpl.data());
  }
  ~TempTree() { fs::remove_all(root_); }
  fs::path write(const std::string& rel, const std::string& text) const {
    const fs::path p = root_ / rel;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p;
  }
  const fs::path& root() const { return root_; }

 private:
  fs::path root_;
};

constexpr const char* kProfile = R"(device:
  protocol: cola-b
  port: 2112
  start_deg: -135
  end_deg: 135
  resolution_deg: 0.3333333333333333
  rate_hz: 15
  range_min_m: 0.05
  range_max_m: 25
  noise_m: 0.02
)";

struct Read {
  CellConfig cell;
  std::string errors;
};
Read read_entry(const std::string& entry, const fs::path& file) {
  config::Errors errors;
  const YAML::Node root = YAML::Load("scanners:\n  - " + entry + "\n");
  Read out{read_cell(config::Reader(root, "cell", errors), file), errors.to_string()};
  return out;
}

TEST(DeviceProfile, EveryShippedProfileLoadsWithItsDatasheetGeometry) {
  struct Want {
    const char* name;
    ScanProtocol protocol;
    int port;
    int beams;          // (end - start) / resolution + 1
    double start_deg;
  };
  const Want wants[] = {
      {"lms1xx", ScanProtocol::kColaA, 2111, 1081, -135.0},  // 270 / 0.25
      {"lms5xx", ScanProtocol::kColaA, 2111, 761, -95.0},    // 190 / 0.25
      {"tim5xx", ScanProtocol::kColaB, 2112, 811, -135.0},   // 270 / (1/3)
      {"tim7xx", ScanProtocol::kColaB, 2112, 811, -135.0},
      {"ust10lx", ScanProtocol::kScip2, 10940, 1081, -135.0},
      {"urg04lx", ScanProtocol::kScip2, 10940, 682, -119.53125},  // steps 44..725, front 384
  };
  const fs::path dir = SSM_SOURCE_DIR "/config/devices";
  std::vector<std::string> names;
  for (const auto& w : wants) names.push_back(w.name);
  std::sort(names.begin(), names.end());
  EXPECT_EQ(device_profile_names(dir), names);
  for (const auto& w : wants) {
    SCOPED_TRACE(w.name);
    const DeviceProfile d = load_device_profile(dir / (std::string(w.name) + ".yaml"));
    EXPECT_EQ(d.name, w.name);
    EXPECT_EQ(d.protocol, w.protocol);
    EXPECT_EQ(d.port, w.port);
    EXPECT_DOUBLE_EQ(d.start_deg, w.start_deg);
    EXPECT_EQ(std::lround((d.end_deg - d.start_deg) / d.resolution_deg) + 1, w.beams);
    EXPECT_TRUE(d.noise_m.has_value());
  }
}

TEST(DeviceProfile, ProblemsAreListedByTheProfileKeys) {
  TempTree t;
  const fs::path f = t.write("bad.yaml", "device: {protocol: cola-c, port: 0, fov_deg: 270, start_deg: 0, "
                                         "resolution_deg: 0.25, rate_hz: 15, range_min_m: 0, colour: red}\n");
  try {
    load_device_profile(f);
    FAIL() << "no ConfigError";
  } catch (const config::ConfigError& e) {
    const std::string all = e.errors().to_string();
    EXPECT_NE(all.find("device.protocol: 'cola-c': want one of cola-a, cola-b, scip2"), std::string::npos) << all;
    EXPECT_NE(all.find("device.port: must be a TCP port"), std::string::npos) << all;
    EXPECT_NE(all.find("device.start_deg: give either fov_deg or start_deg + end_deg"), std::string::npos) << all;
    EXPECT_NE(all.find("device.range_max_m: missing"), std::string::npos) << all;
    EXPECT_NE(all.find("device.colour: unknown key"), std::string::npos) << all;
  }
}

TEST(DeviceProfile, ANameIsLookedUpInDevicesDirsFromTheFileUpToTheRoot) {
  const auto c = device_profile_candidates("/a/b/cell.yaml", "tim5xx");
  const std::vector<fs::path> want = {"/a/b/devices/tim5xx.yaml", "/a/b/config/devices/tim5xx.yaml",
                                      "/a/devices/tim5xx.yaml",   "/a/config/devices/tim5xx.yaml",
                                      "/devices/tim5xx.yaml",     "/config/devices/tim5xx.yaml"};
  EXPECT_EQ(c, want);
  // A path names one file; a name with a directory in it names none.
  EXPECT_EQ(device_profile_candidates("/a/b/cell.yaml", "/x/my.yaml"), std::vector<fs::path>{"/x/my.yaml"});
  EXPECT_TRUE(device_profile_candidates("/a/b/cell.yaml", "../etc/passwd").empty());
}

TEST(DeviceProfile, ACellEntryTakesTheProfileAndOverridesItsKeys) {
  TempTree t;
  t.write("devices/tim5xx.yaml", kProfile);
  const fs::path cell_file = t.root() / "cells" / "c.yaml";  // finds ../devices/
  const Read plain = read_entry("{id: a, x: 1, y: 0, yaw_deg: 90, device: tim5xx}", cell_file);
  ASSERT_TRUE(plain.errors.empty()) << plain.errors;
  const ScannerConfig& s = plain.cell.scanners.at(0);
  EXPECT_EQ(s.protocol, ScanProtocol::kColaB);
  EXPECT_EQ(s.port, 2112);
  EXPECT_EQ(s.beam_count(), 811);
  EXPECT_NEAR(s.angle_min_rad(), deg_to_rad(-135.0), 1e-12);
  EXPECT_DOUBLE_EQ(s.rate_hz, 15.0);
  EXPECT_DOUBLE_EQ(s.range_max_m, 25.0);
  EXPECT_DOUBLE_EQ(s.noise_m, 0.02);
  EXPECT_NEAR(s.pose.yaw_rad, deg_to_rad(90.0), 1e-12);

  // The entry crops the start (the profile's end stays) and moves the port.
  const Read crop = read_entry("{id: a, x: 1, y: 0, yaw_deg: 0, device: tim5xx, start_deg: -45, port: 3000}", cell_file);
  ASSERT_TRUE(crop.errors.empty()) << crop.errors;
  EXPECT_EQ(crop.cell.scanners[0].port, 3000);
  EXPECT_EQ(crop.cell.scanners[0].beam_count(), 541);  // 180 deg / (1/3 deg) + 1
  EXPECT_NEAR(crop.cell.scanners[0].angle_min_rad(), deg_to_rad(-45.0), 1e-12);

  // An entry's fov_deg replaces the profile's start/end.
  const Read fov = read_entry("{id: a, x: 1, y: 0, yaw_deg: 0, device: tim5xx, fov_deg: 90}", cell_file);
  ASSERT_TRUE(fov.errors.empty()) << fov.errors;
  EXPECT_EQ(fov.cell.scanners[0].beam_count(), 271);
  EXPECT_NEAR(fov.cell.scanners[0].angle_min_rad(), deg_to_rad(-45.0), 1e-12);

  // A profile's fov_deg is its start/end: the entry may crop one end of it.
  t.write("devices/sym.yaml", "device: {protocol: cola-a, port: 2111, fov_deg: 180, resolution_deg: 0.5, rate_hz: 10,"
                              " range_min_m: 0.1, range_max_m: 8, noise_m: 0.01}\n");
  const Read end = read_entry("{id: a, x: 1, y: 0, yaw_deg: 0, device: sym, end_deg: 45}", cell_file);
  ASSERT_TRUE(end.errors.empty()) << end.errors;
  EXPECT_EQ(end.cell.scanners[0].beam_count(), 271);  // -90 .. 45 deg at 0.5 deg
  EXPECT_NEAR(end.cell.scanners[0].angle_min_rad(), deg_to_rad(-90.0), 1e-12);
}

TEST(DeviceProfile, TheRepositoryCellsFindConfigDevices) {
  const Read r = read_entry("{id: a, x: 0, y: 0, yaw_deg: 0, device: ust10lx}",
                            SSM_SOURCE_DIR "/config/cells/any_cell.yaml");
  ASSERT_TRUE(r.errors.empty()) << r.errors;
  EXPECT_EQ(r.cell.scanners[0].protocol, ScanProtocol::kScip2);
  EXPECT_EQ(r.cell.scanners[0].port, 10940);
  EXPECT_EQ(r.cell.scanners[0].beam_count(), 1081);
  EXPECT_DOUBLE_EQ(r.cell.scanners[0].rate_hz, 40.0);
}

TEST(DeviceProfile, AnUnknownOrBadProfileIsAProblemOfTheEntry) {
  TempTree t;
  const fs::path cell_file = t.root() / "c.yaml";
  const Read unknown = read_entry("{id: a, x: 0, y: 0, yaw_deg: 0, device: nosuch}", cell_file);
  EXPECT_NE(unknown.errors.find("cell.scanners[0].device: 'nosuch': no device profile (looked for " +
                                (t.root() / "devices" / "nosuch.yaml").string() + ", " +
                                (t.root() / "config" / "devices" / "nosuch.yaml").string()),
            std::string::npos)
      << unknown.errors;
  const fs::path bad = t.write("devices/bad.yaml", "device: {protocol: scip2}\n");
  const Read broken = read_entry("{id: a, x: 0, y: 0, yaw_deg: 0, device: bad}", cell_file);
  EXPECT_NE(broken.errors.find(bad.string() + ": device.port: missing"), std::string::npos) << broken.errors;
}

}  // namespace
}  // namespace ssm::core
