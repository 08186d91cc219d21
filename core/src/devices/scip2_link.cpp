#include "ssm/core/devices/scip2_link.hpp"

#include <stdexcept>

// Placeholder until the SCIP 2.0 codec lands: asking for it fails loudly.
namespace ssm::core::inline devices {

std::unique_ptr<ScannerLink> make_scip2_link() { throw std::invalid_argument("SCIP 2.0 is not implemented yet"); }
std::unique_ptr<ScannerEmulator> make_scip2_emulator(const EmulatedGeometry&) {
  throw std::invalid_argument("SCIP 2.0 is not implemented yet");
}

}  // namespace ssm::core::devices
