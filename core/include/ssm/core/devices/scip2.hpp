#pragma once
// Hokuyo SCIP 2.0, the subset a safety cell needs (docs/scanners/scip2.md):
// the character encodings and line checksum, the commands the driver sends,
// a streaming framer for reply blocks and the decoders for the replies.
// Pure: no sockets, no clocks.
//
// A reply block: the echo of the command line, a status line (2 characters +
// checksum), data lines (each with its checksum), an empty line. Every line
// ends with LF.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ssm::core::inline devices::scip2 {

// ---- encodings
// One character carries 6 bits (character - 0x30); values are 2, 3 or 4
// characters, most significant first. Nothing when a character is outside
// 0x30..0x6F or the width is not 1..4.
std::optional<std::uint32_t> decode_chars(std::string_view chars);
// Appends `value` in `width` characters (its low 6 * width bits).
void encode_chars(std::uint32_t value, int width, std::string& out);
// ((sum of the bytes) & 0x3F) + 0x30.
char checksum(std::string_view bytes);

// ---- limits: what a hostile stream can make the framer hold
inline constexpr std::size_t kMaxDataChars = 64;    // data characters of a scan line
inline constexpr std::size_t kMaxLineBytes = 128;   // any line (parameter lines are the longest)
inline constexpr std::size_t kMaxEchoBytes = 40;    // "MD" + 13 digits + ";" + 16-character tag
inline constexpr std::size_t kMaxBlockLines = 520;  // ME over 4096 steps: 24576 chars / 64 + 3
inline constexpr int kMaxStep = 9999;               // 4 decimal digits

// ---- requests (each ends with LF)
struct ScanCommand {
  bool intensities = false;  // ME (distance + intensity) instead of MD
  int start_step = 0;
  int end_step = 0;
  int cluster = 1;           // adjacent steps merged into one value (00 means 1)
  int interval = 0;          // scans skipped between two sent
  int scans = 0;             // scans to send, 0 = unlimited; in an echo: the scans remaining
};
std::string format_scan_command(const ScanCommand& c);  // "MD0000108001000\n"
// An MD/ME line (without LF, a ";tag" allowed), e.g. a request or an echo.
std::optional<ScanCommand> parse_scan_command(std::string_view line);
// Values per scan: ceil((end - start + 1) / cluster).
int scan_values(const ScanCommand& c);

// ---- framing
struct FramerCounters {
  std::uint64_t blocks = 0;          // complete blocks handed out (well framed or not)
  std::uint64_t garbage_bytes = 0;   // bytes outside any block
};
// One block, or a framing error (an oversized line or too many lines: the
// block is dropped up to its empty line). `text`: the block's lines joined by
// LF without the final empty line, valid until the next feed() or next().
struct Block {
  std::string_view text;
  std::string error;  // empty: well framed
};

class Framer {
 public:
  void feed(std::string_view bytes);
  std::optional<Block> next();
  // A new connection: a partial block is forgotten, not counted.
  void reset();
  const FramerCounters& counters() const { return c_; }

 private:
  enum class State : std::uint8_t { kIdle, kBlock, kSkip };
  void compact();
  std::string buf_;
  std::size_t pos_ = 0;          // start of the current line
  std::size_t block_start_ = 0;  // start of the current block's echo
  std::size_t lines_ = 0;        // lines of the current block so far
  std::size_t consumed_ = 0;     // bytes before this may be dropped
  State state_ = State::kIdle;
  FramerCounters c_;
};

// ---- decoded replies
// The parts of a block: echo, status (2 characters) and the data lines with
// their checksums checked and stripped. Nothing on a bad line; `why` says.
struct Reply {
  std::string_view echo;
  std::string_view status;
  std::vector<std::string_view> lines;  // without checksums
};
// `parameter_lines`: "KEY:VALUE;S" lines (PP, VV, II), whose checksum covers
// the bytes before the ';'; otherwise the checksum covers the whole line.
std::optional<Reply> split_reply(std::string_view block_text, bool parameter_lines, std::string& why);
// The echo's command code: 2 characters, or the whole echo for "SCIP2.0".
std::string_view command_code(std::string_view echo);
bool parameter_command(std::string_view code);  // PP, VV, II

struct Parameters {
  std::string model;       // MODL
  int dmin_mm = 0, dmax_mm = 0;
  int ares = 0;            // steps in a full turn
  int amin = 0, amax = 0;  // first and last measurable step
  int afrt = 0;            // the step straight ahead (the scanner's x axis)
  int scan_rpm = 0;        // standard motor speed
};
// From a PP reply's lines ("MODL:...", "DMIN:20", ...): nothing when a
// value is missing or inconsistent (ARES <= 0, AMIN > AMAX, ...).
std::optional<Parameters> parse_parameters(const std::vector<std::string_view>& lines, std::string& why);
// A KEY's VALUE among "KEY:VALUE" lines.
std::optional<std::string_view> parameter_value(const std::vector<std::string_view>& lines, std::string_view key);

// A decoded MD/ME scan block (status "99").
struct ScanData {
  ScanCommand echo;                    // echoed command, `scans` = scans remaining
  std::uint32_t timestamp_ms = 0;      // 24-bit device clock
  std::vector<std::uint32_t> ranges_mm;
  std::vector<std::uint32_t> intensities;  // ME only
};
// Lines after the status: the timestamp (4 characters), then the data, 64
// characters a line except the last (a value may span two lines). False with
// `why` on a wrong line length or a value count other than the echo asks for.
bool decode_scan(const Reply& reply, ScanData& out, std::string& why);

// ---- device side (the emulator)
// `line` + its checksum character.
std::string with_checksum(std::string_view line);
// A whole block: echo, status + checksum, `lines` verbatim (each already
// with its checksum, see with_checksum and parameter_line), empty line.
std::string format_reply(std::string_view echo, std::string_view status, const std::vector<std::string>& lines = {});
// "KEY:VALUE;" + checksum of "KEY:VALUE".
std::string parameter_line(std::string_view key, std::string_view value);
// An MD/ME scan block for `echo` (its `scans` the count remaining).
std::string format_scan(const ScanCommand& echo, std::uint32_t timestamp_ms, const std::vector<std::uint32_t>& ranges_mm,
                        const std::vector<std::uint32_t>& intensities);

}  // namespace ssm::core::devices::scip2
