#pragma once
// Shared by the ssm_retrack tests: writing LCM messages into a test log and
// reading back the track lists the re-tracking wrote.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "ssm/core/base/time.hpp"
#include "ssm/logger/log_reader.hpp"
#include "ssm/logger/log_writer.hpp"
#include "ssm/track_list_t.hpp"

namespace ssm::test {

// Encodes `m` and writes it as one event of channel `ch` at `t`.
template <class T>
void write(logger::LogWriter& w, const std::string& ch, core::TimeUs t, const T& m) {
  std::vector<std::uint8_t> b(static_cast<std::size_t>(m.getEncodedSize()));
  m.encode(b.data(), 0, static_cast<int>(b.size()));
  w.write(ch, t, b.data(), b.size());
}

// The last TRACKS list of `file` stamped at or before `until_us`.
inline ssm::track_list_t track_list_at(const std::filesystem::path& file, core::TimeUs until_us) {
  const logger::LogReader r(file);
  ssm::track_list_t at{};
  for (std::size_t i = 0; i < r.size(); ++i) {
    const auto e = r.event(i);
    if (e.channel != "TRACKS") continue;
    ssm::track_list_t m;
    EXPECT_GE(m.decode(e.data, 0, static_cast<int>(e.size)), 0);
    if (m.utime <= until_us) at = m;
  }
  return at;
}

}  // namespace ssm::test
