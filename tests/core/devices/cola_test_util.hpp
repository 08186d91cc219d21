#pragma once
// A CoLa-A scan telegram for the tests of the scanner session and the driver.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "ssm/core/devices/cola_a.hpp"

namespace ssm::test {

// Scan k: `beams` ranges of 1000 + k mm, measured at device time scan_us and
// sent at tx_us (both µs since the device started), 25 Hz, 0.25° steps from
// -45° SICK (-135° in the scanner frame).
inline std::string scan_telegram(std::uint32_t k, std::uint32_t scan_us, std::uint32_t tx_us, std::size_t beams) {
  core::cola::ScanTelegram t;
  t.telegram_counter = t.scan_counter = k;
  t.time_since_startup_us = scan_us;
  t.time_of_transmission_us = tx_us;
  t.scan_frequency = 2500;
  t.channels16.push_back({"DIST1", 1.0f, 0.0f, -450000, 2500, std::vector<std::uint32_t>(beams, 1000 + k)});
  return core::cola::format_telegram(t);
}

}  // namespace ssm::test
