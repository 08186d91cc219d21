#pragma once
// The driver's side of one scanner protocol, without I/O: what to send when a
// connection opens, bytes in, whole decoded scans out. One implementation per
// protocol (CoLa-A, CoLa-B, SCIP 2.0); core::ScannerSession owns one and does
// the rest (connecting, stamping, gaps) the same way for all of them.
//
// Contract for every implementation (tests/core/devices/*_link_test.cpp):
//   - bytes may arrive split anywhere or several telegrams at once;
//   - a frame that fails to frame, parse, checksum or decode is counted
//     (`malformed`) and reported as a LinkError, never handed out as a scan;
//   - a partial frame is never acted on; start() forgets it without counting
//     (a frame cut by a disconnect is not the device's fault);
//   - every event is bounded: a hostile stream cannot make it allocate more
//     than its protocol's largest frame.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "ssm/core/cell/scan_protocol.hpp"
#include "ssm/core/devices/device_scan.hpp"

namespace ssm::core::inline devices {

struct LinkCounters {
  std::uint64_t telegrams = 0;      // framed telegrams / reply blocks (any kind)
  std::uint64_t scans = 0;          // decoded scans handed out
  std::uint64_t malformed = 0;      // frame, parse, checksum or decode errors
  std::uint64_t other = 0;          // answers that are not scans
  std::uint64_t device_errors = 0;  // answers saying the device refused a request
  std::uint64_t garbage_bytes = 0;  // bytes outside any frame
  std::uint64_t extra_echoes = 0;   // echoes after the first (multi-echo), not used
};

// An answer that is not a scan (e.g. "sEA LMDscandata 1", a SCIP status).
struct LinkAnswer {
  std::string text;           // printable, for the log
  bool device_error = false;  // the device refused a request
};
// A malformed frame, already counted, with the reason.
struct LinkError {
  std::string what;
};
// Bytes the protocol needs sent now (e.g. the next step of a handshake).
struct LinkSend {
  std::string bytes;
};
using LinkEvent = std::variant<DeviceScan, LinkAnswer, LinkError, LinkSend>;

class ScannerLink {
 public:
  virtual ~ScannerLink() = default;
  virtual ScanProtocol protocol() const = 0;
  // A new connection: forget buffered bytes and protocol state (counters keep
  // running); returns what to send first, in order.
  virtual std::vector<std::string> start() = 0;
  virtual void feed(std::string_view bytes) = 0;
  // The next event, or nothing when more bytes are needed.
  virtual std::optional<LinkEvent> next() = 0;
  // Sent before closing at shutdown: stop the stream.
  virtual std::string stop_request() const = 0;
  virtual LinkCounters counters() const = 0;
  // DeviceScan times lie in [0, this): CoLa 2^32 us; SCIP 2^24 ms.
  virtual std::int64_t device_clock_range_us() const = 0;
};

std::unique_ptr<ScannerLink> make_scanner_link(ScanProtocol protocol);

}  // namespace ssm::core::devices
