#pragma once
// A CoLa-A scan stream: bytes from a TCP connection in, whole decoded scans
// out. Telegrams may arrive split across reads or several in one read; every
// telegram that fails to frame, parse or decode is counted and skipped, so a
// consumer only ever sees complete, count-checked scans (scanner_driver/README.md).
// Pure: no sockets, no clocks.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>

#include "ssm/core/devices/cola_a.hpp"

namespace ssm::core::inline devices::cola {

struct StreamCounters {
  std::uint64_t telegrams = 0;   // framed telegrams (any kind)
  std::uint64_t scans = 0;       // decoded scans handed out
  std::uint64_t malformed = 0;   // parse or decode errors, truncated or oversized frames
  std::uint64_t other = 0;       // non-scan telegrams (answers such as sEA, sFA)
  std::uint64_t device_errors = 0;  // sFA answers
  std::uint64_t garbage_bytes = 0;  // bytes outside STX..ETX
  std::uint64_t extra_echoes = 0;   // echoes after the first (DIST2..), counted, not used
};

// One event of the stream: a scan, a non-scan telegram, or an error
// (already counted) with the reason.
using StreamEvent = std::variant<DecodedScan, OtherTelegram, ParseError>;

class ScanStream {
 public:
  void feed(std::string_view bytes) { framer_.feed(bytes); }
  // The next event, or nothing when more bytes are needed. Truncated and
  // oversized frames detected by the framer come out as ParseError too.
  std::optional<StreamEvent> next();
  // Forgets buffered bytes (a new connection); counters keep running.
  void reset();

  StreamCounters counters() const;

 private:
  Framer framer_;
  StreamCounters c_;
  std::uint64_t truncated_seen_ = 0, oversized_seen_ = 0;
};

}  // namespace ssm::core::devices::cola
