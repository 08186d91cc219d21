// scanner_driver --device: finding a profile, the default directories, and
// the command line's answer to an unknown device.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <fstream>

#include "driver_app.hpp"

namespace ssm::scanner_driver {
namespace {

namespace fs = std::filesystem;
const fs::path kDevices = SSM_SOURCE_DIR "/config/devices";

TEST(DeviceOption, ANameIsFoundInTheFirstDirectoryThatHasIt) {
  const core::DeviceProfile tim = find_device("tim5xx", {"/nonexistent", kDevices});
  EXPECT_EQ(tim.protocol, core::ScanProtocol::kColaB);
  EXPECT_EQ(tim.port, 2112);
  EXPECT_DOUBLE_EQ(tim.range_max_m, 25.0);

  std::string tmpl = (fs::temp_directory_path() / "ssm_device_option_XXXXXX").string();
  const fs::path own = ::mkdtemp(tmpl.data());
  std::ofstream(own / "tim5xx.yaml") << "device: {protocol: cola-a, port: 3000, fov_deg: 90, resolution_deg: 0.5, "
                                        "rate_hz: 10, range_min_m: 0.1, range_max_m: 8}\n";
  EXPECT_EQ(find_device("tim5xx", {own, kDevices}).port, 3000);
  EXPECT_EQ(find_device((own / "tim5xx.yaml").string(), {}).port, 3000);  // a path: no lookup
  fs::remove_all(own);
}

TEST(DeviceOption, AnUnknownDeviceListsWhereItLookedAndTheKnownProfiles) {
  try {
    find_device("lms999", {"/nonexistent", kDevices});
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "--device lms999: no such profile in /nonexistent, " + kDevices.string() +
                                         "; known: lms1xx, lms5xx, tim5xx, tim7xx, urg04lx, ust10lx"
                                         " (or give a profile's .yaml path)");
  }
  // A name with a directory in it is not looked up in the directories.
  EXPECT_THROW(find_device("../devices/tim5xx", {kDevices / "x"}), std::runtime_error);
}

TEST(DeviceOption, DefaultDirectoriesAreTheWorkingDirectoryThenTheSourceTree) {
  const std::vector<fs::path> want{"config/devices", "/src/ssm/config/devices"};
  EXPECT_EQ(default_device_dirs("/src/ssm/build-x/bin/scanner_driver"), want);
}

// The process itself: exit 2 and the known profiles on stderr, before it
// needs a key or a network.
TEST(DeviceOption, TheDriverExitsWith2OnAnUnknownDevice) {
  const std::string cmd = std::string(SCANNER_DRIVER_BIN) + " --id t --host 127.0.0.1 --key-file /nonexistent" +
                          " --device nosuch --devices-dir " + kDevices.string() + " 2>&1";
  FILE* p = ::popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string out;
  std::array<char, 256> buf{};
  while (std::fgets(buf.data(), buf.size(), p)) out += buf.data();
  const int status = ::pclose(p);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2) << out;
  EXPECT_NE(out.find("--device nosuch: no such profile in " + kDevices.string() +
                     "; known: lms1xx, lms5xx, tim5xx, tim7xx, urg04lx, ust10lx"),
            std::string::npos)
      << out;
}

}  // namespace
}  // namespace ssm::scanner_driver
