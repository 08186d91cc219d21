#pragma once
// CoLa-A as a ScannerLink (driver side) and a ScannerEmulator (device side).
// Driver: on connect `sEN LMDscandata 1`; scans are `sSN LMDscandata`
// telegrams (cola_a.hpp); stop `sEN LMDscandata 0`. Emulator: answers those
// two requests with `sEA LMDscandata 1|0`, anything else with `sFA 1`.
#include <memory>

#include "ssm/core/devices/scanner_emulator.hpp"
#include "ssm/core/devices/scanner_link.hpp"

namespace ssm::core::inline devices {

std::unique_ptr<ScannerLink> make_cola_a_link();
std::unique_ptr<ScannerEmulator> make_cola_a_emulator(const EmulatedGeometry& geometry);

}  // namespace ssm::core::devices
