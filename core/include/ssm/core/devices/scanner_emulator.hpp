#pragma once
// The device's side of one scanner protocol, without I/O: what ssm_sim's
// emulated scanner answers a client and how it sends a scan. One per client
// connection (a SCIP client's scan count, a CoLa client's stream flag are per
// connection). Implementations sit next to their protocol's link.
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "ssm/core/cell/scan_protocol.hpp"

namespace ssm::core::inline devices {

// What the emulated device is: its beams in the scanner frame, rate, range limits.
struct EmulatedGeometry {
  double angle_min_rad = 0.0;  // frame angle of beam 0 (counter-clockwise from the scanner's x axis)
  double resolution_rad = 0.0;
  int beam_count = 0;
  double rate_hz = 0.0;
  double range_min_m = 0.05;
  double range_max_m = 0.0;
  std::uint32_t serial = 0;
};

// One measured scan, every beam of the geometry.
struct EmulatedScan {
  std::uint32_t counter = 0;
  std::uint64_t device_scan_us = 0;          // device clock since start-up, not wrapped (the emulator wraps it)
  std::uint64_t device_transmission_us = 0;
  std::vector<double> ranges_m;              // 0 = no echo
  std::vector<float> intensities;            // same size, 0 without echo
};

class ScannerEmulator {
 public:
  virtual ~ScannerEmulator() = default;
  // Bytes from the client; returns the answer to send (possibly empty).
  virtual std::string on_bytes(std::string_view bytes) = 0;
  // The client asked for scans (and, for SCIP, has some left to receive).
  virtual bool streaming() const = 0;
  // The bytes this client receives for one scan; empty when not streaming.
  virtual std::string scan_bytes(const EmulatedScan& scan) = 0;
  // Requests the emulation did not understand or refused.
  virtual std::uint64_t bad_requests() const = 0;
};

std::unique_ptr<ScannerEmulator> make_scanner_emulator(ScanProtocol protocol, const EmulatedGeometry& geometry);

}  // namespace ssm::core::devices
