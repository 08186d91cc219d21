#pragma once
// SCIP 2.0 as a ScannerLink (driver side) and a ScannerEmulator (device side).
#include <memory>

#include "ssm/core/devices/scanner_emulator.hpp"
#include "ssm/core/devices/scanner_link.hpp"

namespace ssm::core::inline devices {

std::unique_ptr<ScannerLink> make_scip2_link();
std::unique_ptr<ScannerEmulator> make_scip2_emulator(const EmulatedGeometry& geometry);

}  // namespace ssm::core::devices
