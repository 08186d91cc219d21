#include "ssm/core/devices/cola_b_link.hpp"

#include <stdexcept>

// Placeholder until the CoLa-B codec lands: asking for it fails loudly.
namespace ssm::core::inline devices {

std::unique_ptr<ScannerLink> make_cola_b_link() { throw std::invalid_argument("CoLa-B is not implemented yet"); }
std::unique_ptr<ScannerEmulator> make_cola_b_emulator(const EmulatedGeometry&) {
  throw std::invalid_argument("CoLa-B is not implemented yet");
}

}  // namespace ssm::core::devices
