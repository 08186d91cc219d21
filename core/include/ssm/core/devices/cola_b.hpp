#pragma once
// SICK CoLa-B (binary) telegrams, as sent by TiM/LMS1xx/LMS5xx scanners on
// their binary port (docs/scanners/cola.md has every field):
//   02 02 02 02 | payload length, uint32 big-endian | payload | XOR of the payload bytes
// The payload starts like CoLa-A ("sSN LMDscandata "), then the arguments
// in big-endian binary. Scan data decodes into the same cola::ScanTelegram
// as CoLa-A, so cola::decode_scan turns either into a DeviceScan.
// Pure: bytes in, values out; no sockets, no clocks.
#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "ssm/core/devices/cola_a.hpp"

namespace ssm::core::inline devices::colab {

inline constexpr std::string_view kMarker{"\x02\x02\x02\x02", 4};
inline constexpr std::size_t kHeaderBytes = 8;  // marker + length
// Largest payload accepted. The largest legal scan telegram we know of is an
// LMS5xx with 5 echoes and 5 RSSI channels of 1141 16-bit values (~23 KB);
// 64 KiB leaves room and bounds what a hostile length can make us buffer.
inline constexpr std::size_t kMaxPayloadBytes = 64 * 1024;
// Shortest payload: a command type ("sFA").
inline constexpr std::size_t kMinPayloadBytes = 3;

std::uint8_t checksum(std::string_view payload);
// Marker, length, payload, checksum.
std::string frame(std::string_view payload);

// A telegram that is not scan data: "<kind> <name> <binary args>", e.g.
// "sAN Run \x01". sFA has no name: "sFA" + uint16 error code.
struct Message {
  std::string kind;  // sMN, sAN, sEN, sEA, sRN, sRA, sWN, sWA, sSN, sFA
  std::string name;  // "Run", "LMDscandata", ... ("" for sFA)
  std::string args;  // raw binary arguments

  std::string payload() const;
  // Printable, for logs: "sAN Run 01", "sFA 0003" (arguments in hex).
  std::string text() const;
};

using Parsed = std::variant<cola::ScanTelegram, Message, cola::ParseError>;

// Parses one payload (framing already checked). `sSN|sRA LMDscandata` with
// more than one argument byte is scan data; anything else is a Message.
Parsed parse_payload(std::string_view payload);

// The scan telegram as a payload (frame() it to send).
std::string encode_scan(const cola::ScanTelegram& t);

// Requests, as payloads.
std::string set_access_mode_request(std::uint8_t level, std::uint32_t password_hash);
std::string scandata_request(bool on);  // sEN LMDscandata 0|1
std::string run_request();              // sMN Run
std::string scan_config_request();      // sRN LMPscancfg
std::string device_state_request();     // sRN SCdevicestate

// Arguments of `sRA LMPscancfg`.
struct ScanSector {
  std::uint32_t resolution = 0;  // 1/10000 degree
  std::int32_t start_angle = 0;  // 1/10000 degree, SICK convention
  std::int32_t stop_angle = 0;
};
struct ScanConfig {
  std::uint32_t scan_frequency = 0;  // 1/100 Hz
  std::vector<ScanSector> sectors;
};
inline constexpr std::uint16_t kMaxSectors = 4;
std::variant<ScanConfig, cola::ParseError> parse_scan_config(std::string_view args);
std::string encode_scan_config(const ScanConfig& c);

// The error code of an sFA answer, when it has one.
std::optional<std::uint16_t> error_code(const Message& m);

// A framing fault, already counted by the framer.
struct FrameError {
  std::string what;
};
using FrameEvent = std::variant<std::string, FrameError>;  // a checked payload, or a fault

// Splits a byte stream into checked payloads. Bytes before a marker are
// garbage (counted). A length below kMinPayloadBytes or above
// kMaxPayloadBytes, or a wrong checksum, drops the first marker byte and
// searches again (so a real frame right behind a bad one is still found);
// each such fault is counted once and reported in stream order. A frame is
// handed out only when all of it and its checksum have arrived; the buffer
// never holds more than one largest frame.
class Framer {
 public:
  void feed(std::string_view bytes);
  std::optional<FrameEvent> next();
  // A new connection: forgets buffered bytes and a partial frame without
  // counting them; counters keep running.
  void reset();

  std::uint64_t garbage_bytes() const { return garbage_bytes_; }
  std::uint64_t bad_checksums() const { return bad_checksums_; }
  std::uint64_t bad_lengths() const { return bad_lengths_; }  // below the minimum
  std::uint64_t oversized() const { return oversized_; }
  std::size_t buffered_bytes() const { return buf_.size(); }

 private:
  void scan();

  std::string buf_;
  std::deque<FrameEvent> ready_;
  std::uint64_t garbage_bytes_ = 0, bad_checksums_ = 0, bad_lengths_ = 0, oversized_ = 0;
};

}  // namespace ssm::core::devices::colab
