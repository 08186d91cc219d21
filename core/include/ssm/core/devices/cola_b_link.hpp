#pragma once
// CoLa-B as a ScannerLink (driver side) and a ScannerEmulator (device side).
#include <memory>

#include "ssm/core/devices/scanner_emulator.hpp"
#include "ssm/core/devices/scanner_link.hpp"

namespace ssm::core::inline devices {

std::unique_ptr<ScannerLink> make_cola_b_link();
std::unique_ptr<ScannerEmulator> make_cola_b_emulator(const EmulatedGeometry& geometry);

}  // namespace ssm::core::devices
