#pragma once
// CoLa-B (binary, cola_b.hpp) as a ScannerLink (driver side) and a
// ScannerEmulator (device side). Driver: on connect the binary
// `sEN LMDscandata 1`; scans are binary `sSN LMDscandata` telegrams; stop
// `sEN LMDscandata 0`. Emulator: answers `sEN LMDscandata 0|1` (sEA),
// `sMN SetAccessMode` and `sMN Run` (sAN, success), `sRN SCdevicestate`
// (sRA, ready) and `sRN LMPscancfg` (sRA, the geometry's frequency and
// sector); anything else with `sFA` error code 3.
#include <memory>

#include "ssm/core/devices/scanner_emulator.hpp"
#include "ssm/core/devices/scanner_link.hpp"

namespace ssm::core::inline devices {

std::unique_ptr<ScannerLink> make_cola_b_link();
std::unique_ptr<ScannerEmulator> make_cola_b_emulator(const EmulatedGeometry& geometry);

}  // namespace ssm::core::devices
