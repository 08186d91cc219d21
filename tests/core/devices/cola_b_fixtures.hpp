#pragma once
// Recorded SICK CoLa-B frames for the tests (tests/data/devices/sick/*.hex:
// one frame per line in hex, '#' lines say where they come from).
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "ssm/core/devices/cola_b.hpp"

namespace ssm::test {

// The frames of a fixture file, in order.
inline std::vector<std::string> recorded_frames(const std::string& name) {
  std::ifstream in(std::string(SSM_SOURCE_DIR) + "/tests/data/devices/sick/" + name);
  EXPECT_TRUE(in.good()) << name;
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::string bytes;
    for (std::size_t i = 0; i + 1 < line.size(); i += 2)
      bytes.push_back(static_cast<char>(std::stoi(line.substr(i, 2), nullptr, 16)));
    out.push_back(bytes);
  }
  return out;
}

// The payload of a whole frame (without marker, length and checksum).
inline std::string payload_of(const std::string& framed) {
  return framed.substr(core::colab::kHeaderBytes, framed.size() - core::colab::kHeaderBytes - 1);
}

}  // namespace ssm::test
