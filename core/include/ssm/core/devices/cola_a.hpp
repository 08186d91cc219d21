#pragma once
// SICK CoLa-A (ASCII) LMDscandata telegrams, as sent by LMS1xx/LMS5xx/TiM
// scanners (scanner_driver/README.md): STX (0x02) <tokens separated by spaces> ETX (0x03),
// numbers in hexadecimal. Pure: bytes in, values out; no sockets, no clocks.
//
// Supported subset: `sSN LMDscandata` / `sRA LMDscandata` scan data with every
// header field, encoders, 16-bit channels (DIST1.., RSSI1..), 8-bit channels,
// and the optional position, name, comment, time and event blocks; any other
// telegram (e.g. the `sEA LMDscandata 1` answer) is returned as plain text.
//
// Angle convention on the wire (SICK's): 0 degrees is the scanner's right
// (-90 degrees in the scanner's counter-clockwise frame), so
//   cola_angle = frame_angle + 90 deg.
// A 270 degree scanner starts at -45 degrees (-450000). `frame_angle_rad` undoes it.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "ssm/core/devices/device_scan.hpp"
#include "ssm/core/devices/scanner_emulator.hpp"

namespace ssm::core::inline devices::cola {

inline constexpr char kStx = '\x02';
inline constexpr char kEtx = '\x03';
// Offset between SICK's angle zero and the scanner frame's x axis, 1/10000 degree.
inline constexpr std::int32_t kFrameToColaAngle = 900000;
// Limits that bound what a hostile stream can make us allocate.
inline constexpr std::size_t kMaxTelegramBytes = 256 * 1024;
inline constexpr std::uint32_t kMaxValues = 16384;
inline constexpr std::uint32_t kMaxChannels = 16;
inline constexpr std::uint32_t kMaxEncoders = 8;
inline constexpr std::size_t kPositionValues = 8;
// Device name and comment (SICK allows 16 and 128 characters; generous).
inline constexpr std::uint32_t kMaxStringBytes = 256;

struct Encoder {
  std::uint32_t position = 0;
  std::uint32_t speed = 0;
};

struct Channel {
  std::string name;           // DIST1, DIST2, RSSI1, ...
  float scale = 1.0f;         // IEEE-754 float, sent as 8 hex digits
  float offset = 0.0f;
  std::int32_t start_angle = 0;  // 1/10000 degree, SICK convention, signed
  std::uint32_t step = 0;        // 1/10000 degree
  std::vector<std::uint32_t> values;
};

struct DeviceTime {
  std::uint32_t year = 0, month = 0, day = 0, hour = 0, minute = 0, second = 0, microsecond = 0;
};

// Event info block (CoLa-B only; CoLa-A rejects a telegram that has one).
struct EventInfo {
  std::string type;  // 4 characters, e.g. "FDIN"
  std::uint32_t encoder_position = 0;
  std::uint32_t time_us = 0;
  std::int32_t angle = 0;  // 1/10000 degree
};

struct ScanTelegram {
  std::string command = "sSN";  // sSN (stream) or sRA (polled)
  std::uint32_t version = 1;
  std::uint32_t device_number = 1;
  std::uint32_t serial = 0;
  std::uint32_t status1 = 0, status2 = 0;
  std::uint32_t telegram_counter = 0;
  std::uint32_t scan_counter = 0;
  std::uint32_t time_since_startup_us = 0;
  std::uint32_t time_of_transmission_us = 0;
  std::uint32_t inputs1 = 0, inputs2 = 0;
  std::uint32_t outputs1 = 0, outputs2 = 0;
  std::uint32_t reserved = 0;
  std::uint32_t scan_frequency = 0;         // 1/100 Hz
  std::uint32_t measurement_frequency = 0;  // 100 Hz units
  std::vector<Encoder> encoders;
  std::vector<Channel> channels16;
  std::vector<Channel> channels8;
  // Position block when present, raw, kPositionValues of them: x, y, z,
  // rotation x, y, z (REAL, float32 bits), rotation type, transmit-name flag.
  std::optional<std::vector<std::uint32_t>> position;
  std::optional<std::string> device_name;
  std::optional<std::string> comment;
  std::optional<DeviceTime> time;
  std::optional<EventInfo> event;

  const Channel* find16(std::string_view name) const;
};

// Anything that is not scan data, e.g. "sEA LMDscandata 1".
struct OtherTelegram {
  std::string text;
};

struct ParseError {
  std::string what;  // e.g. "DIST1: value count 1081 but 1080 values"
};

using Parsed = std::variant<ScanTelegram, OtherTelegram, ParseError>;

// Parses the body of one telegram (between STX and ETX, without them).
Parsed parse_telegram(std::string_view body);

// Formats a scan telegram, framed by STX/ETX (what a scanner sends).
std::string format_telegram(const ScanTelegram& t);
// Frames a command, e.g. frame("sEN LMDscandata 1").
std::string frame(std::string_view body);

// Hex helpers (exposed for tests). Tokens may carry a leading '+'/'-' sign
// only where SICK allows decimal; we accept plain upper/lower hex here.
std::optional<std::uint32_t> parse_hex_u32(std::string_view token);
std::string float_to_hex(float v);
std::optional<float> hex_to_float(std::string_view token);

// Splits a byte stream into telegram bodies. Bytes outside STX..ETX are
// garbage (counted); an STX inside a telegram restarts it (the partial one is
// counted as truncated); a telegram longer than kMaxTelegramBytes is dropped.
class Framer {
 public:
  // Appends bytes; complete bodies become available through next().
  void feed(std::string_view bytes);
  std::optional<std::string> next();
  void reset();

  std::uint64_t garbage_bytes() const { return garbage_bytes_; }
  std::uint64_t truncated() const { return truncated_; }
  std::uint64_t oversized() const { return oversized_; }
  std::size_t buffered_bytes() const { return current_.size(); }

 private:
  bool in_telegram_ = false;
  bool skipping_oversized_ = false;
  std::string current_;
  std::vector<std::string> ready_;
  std::size_t ready_pos_ = 0;
  std::uint64_t garbage_bytes_ = 0, truncated_ = 0, oversized_ = 0;
};

// A decoded scan in the scanner's own counter-clockwise frame (range_max_m:
// the largest encodable range, (65535 x scale + offset) mm; intensities from RSSI1).
using DecodedScan = DeviceScan;

// DIST1 -> ranges (value x scale + offset, mm -> m; raw 0 stays 0), RSSI1 ->
// intensities (same beam count required); further echoes (DIST2..) are
// counted in extra_echoes and not used. Errors name the problem.
std::variant<DecodedScan, ParseError> decode_scan(const ScanTelegram& t);

// The telegram an emulated scanner sends for one scan (either CoLa):
// DIST1 in mm (scale 1.0) and RSSI1, 16-bit, every beam of the geometry.
ScanTelegram emulated_telegram(const EmulatedGeometry& g, const EmulatedScan& s);

// Frame angle (CCW from the scanner's x axis) <-> SICK 1/10000 degree.
double frame_angle_rad(std::int32_t cola_angle);
std::int32_t cola_angle_from_frame_rad(double frame_rad);

}  // namespace ssm::core::devices::cola
