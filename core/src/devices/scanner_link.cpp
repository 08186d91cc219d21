#include "ssm/core/devices/scanner_link.hpp"

#include "ssm/core/devices/cola_a_link.hpp"
#include "ssm/core/devices/cola_b_link.hpp"
#include "ssm/core/devices/scip2_link.hpp"

namespace ssm::core::inline devices {

std::unique_ptr<ScannerLink> make_scanner_link(ScanProtocol protocol) {
  switch (protocol) {
    case ScanProtocol::kColaA: return make_cola_a_link();
    case ScanProtocol::kColaB: return make_cola_b_link();
    case ScanProtocol::kScip2: return make_scip2_link();
  }
  return make_cola_a_link();
}

std::unique_ptr<ScannerEmulator> make_scanner_emulator(ScanProtocol protocol, const EmulatedGeometry& geometry) {
  switch (protocol) {
    case ScanProtocol::kColaA: return make_cola_a_emulator(geometry);
    case ScanProtocol::kColaB: return make_cola_b_emulator(geometry);
    case ScanProtocol::kScip2: return make_scip2_emulator(geometry);
  }
  return make_cola_a_emulator(geometry);
}

}  // namespace ssm::core::devices
