#include "ssm/core/devices/scip2.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cstdio>

namespace ssm::core::inline devices::scip2 {

namespace {

constexpr char kFirstChar = 0x30;
constexpr char kLastChar = 0x6F;  // 0x30 + 63

bool printable(char c) { return c >= 0x20 && c <= 0x7E; }

// Echoes the framer recognises at the start of a block (the commands of the
// SCIP 2.0 specification); anything else before them is garbage.
constexpr std::array<std::string_view, 20> kCodes{"MD", "ME", "MS", "GD", "GE", "GS", "PP", "VV", "II", "BM",
                                                  "QT", "TM", "RS", "RT", "RB", "SS", "CR", "HS", "DB", "SC"};

bool known_code(std::string_view s) {
  return s.size() >= 2 && std::find(kCodes.begin(), kCodes.end(), s.substr(0, 2)) != kCodes.end();
}

// Where an echo starts in `line` (after any garbage), or npos.
std::size_t find_echo(std::string_view line) {
  std::size_t from = 0;
  for (std::size_t i = 0; i < line.size(); ++i)
    if (!printable(line[i])) from = i + 1;
  for (std::size_t p = from; p + 2 <= line.size(); ++p)
    if (known_code(line.substr(p)) && line.size() - p <= kMaxEchoBytes) return p;
  return std::string_view::npos;
}

bool digits(std::string_view s, int& out) {
  if (s.empty()) return false;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc{} && end == s.data() + s.size() && s.front() != '-' && s.front() != '+';
}

}  // namespace

// ---- encodings

std::optional<std::uint32_t> decode_chars(std::string_view chars) {
  if (chars.empty() || chars.size() > 4) return std::nullopt;
  std::uint32_t v = 0;
  for (const char c : chars) {
    if (c < kFirstChar || c > kLastChar) return std::nullopt;
    v = (v << 6) | static_cast<std::uint32_t>(c - kFirstChar);
  }
  return v;
}

void encode_chars(std::uint32_t value, int width, std::string& out) {
  for (int i = width - 1; i >= 0; --i) out.push_back(static_cast<char>(kFirstChar + ((value >> (6 * i)) & 0x3F)));
}

char checksum(std::string_view bytes) {
  unsigned sum = 0;
  for (const char c : bytes) sum += static_cast<unsigned char>(c);
  return static_cast<char>((sum & 0x3F) + 0x30);
}

std::string with_checksum(std::string_view line) {
  std::string s(line);
  s.push_back(checksum(line));
  return s;
}

// ---- requests

std::string format_scan_command(const ScanCommand& c) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%s%04d%04d%02d%01d%02d\n", c.intensities ? "ME" : "MD", c.start_step, c.end_step,
                c.cluster, c.interval, c.scans);
  return buf;
}

std::optional<ScanCommand> parse_scan_command(std::string_view line) {
  // "MD" ssss eeee cc s nn [";" tag]
  if (line.size() < 15 || (line.size() > 15 && line[15] != ';')) return std::nullopt;
  ScanCommand c;
  if (line.substr(0, 2) == "ME") c.intensities = true;
  else if (line.substr(0, 2) != "MD") return std::nullopt;
  if (!digits(line.substr(2, 4), c.start_step) || !digits(line.substr(6, 4), c.end_step) ||
      !digits(line.substr(10, 2), c.cluster) || !digits(line.substr(12, 1), c.interval) ||
      !digits(line.substr(13, 2), c.scans))
    return std::nullopt;
  c.cluster = std::max(c.cluster, 1);  // 00 merges nothing, as 01
  return c;
}

int scan_values(const ScanCommand& c) {
  if (c.end_step < c.start_step || c.cluster < 1) return 0;
  return (c.end_step - c.start_step + c.cluster) / c.cluster;
}

// ---- framing

void Framer::feed(std::string_view bytes) {
  compact();
  buf_.append(bytes);
}

void Framer::reset() {
  buf_.clear();
  pos_ = block_start_ = lines_ = consumed_ = 0;
  state_ = State::kIdle;
}

void Framer::compact() {
  if (consumed_ == 0) return;
  buf_.erase(0, consumed_);
  pos_ -= consumed_;
  block_start_ = block_start_ >= consumed_ ? block_start_ - consumed_ : 0;
  consumed_ = 0;
}

std::optional<Block> Framer::next() {
  compact();
  for (;;) {
    const std::size_t lf = buf_.find('\n', pos_);
    if (lf == std::string::npos) {
      const std::size_t partial = buf_.size() - pos_;
      if (partial <= kMaxLineBytes) return std::nullopt;
      if (state_ == State::kIdle) {  // keep what could still be the start of an echo
        c_.garbage_bytes += partial - kMaxEchoBytes;
        buf_.erase(pos_, partial - kMaxEchoBytes);
        return std::nullopt;
      }
      buf_.resize(pos_ + 1);  // skipping: one byte says the line is not empty
      if (state_ == State::kSkip) return std::nullopt;
      state_ = State::kSkip;
      ++c_.blocks;
      consumed_ = pos_;
      return Block{{}, "a line longer than " + std::to_string(kMaxLineBytes) + " bytes"};
    }
    const std::string_view line(buf_.data() + pos_, lf - pos_);
    const std::size_t next_pos = lf + 1;
    switch (state_) {
      case State::kIdle: {
        const std::size_t p = line.empty() ? std::string_view::npos : find_echo(line);
        if (p == std::string_view::npos) {
          c_.garbage_bytes += line.size() + 1;
        } else {
          c_.garbage_bytes += p;
          block_start_ = pos_ + p;
          lines_ = 1;
          state_ = State::kBlock;
        }
        pos_ = next_pos;
        if (state_ == State::kIdle) consumed_ = pos_;
        break;
      }
      case State::kBlock: {
        if (line.empty() && lines_ == 1) {  // an "echo" without status: junk
          c_.garbage_bytes += next_pos - block_start_;
          state_ = State::kIdle;
          pos_ = consumed_ = next_pos;
          break;
        }
        if (line.empty()) {
          const std::string_view text(buf_.data() + block_start_, pos_ - 1 - block_start_);
          state_ = State::kIdle;
          pos_ = consumed_ = next_pos;
          ++c_.blocks;
          return Block{text, {}};
        }
        if (lines_ == 1 && line.size() != 3) {
          // No status line: the "echo" was garbage; this line may be an echo.
          c_.garbage_bytes += pos_ - block_start_;
          state_ = State::kIdle;
          consumed_ = pos_;
          break;
        }
        ++lines_;
        pos_ = next_pos;
        if (line.size() > kMaxLineBytes || lines_ > kMaxBlockLines) {
          state_ = State::kSkip;
          consumed_ = pos_;
          ++c_.blocks;
          return Block{{}, line.size() > kMaxLineBytes
                               ? "a line longer than " + std::to_string(kMaxLineBytes) + " bytes"
                               : "more than " + std::to_string(kMaxBlockLines) + " lines"};
        }
        break;
      }
      case State::kSkip:
        if (line.empty()) state_ = State::kIdle;
        pos_ = consumed_ = next_pos;
        break;
    }
  }
}

// ---- decoded replies

std::string_view command_code(std::string_view echo) {
  if (echo.rfind("SCIP2.0", 0) == 0) return echo.substr(0, 7);
  return echo.substr(0, std::min<std::size_t>(2, echo.size()));
}

bool parameter_command(std::string_view code) { return code == "PP" || code == "VV" || code == "II"; }

std::optional<Reply> split_reply(std::string_view text, bool parameter_lines, std::string& why) {
  Reply r;
  std::size_t at = 0;
  int index = 0;
  while (at <= text.size()) {
    std::size_t lf = text.find('\n', at);
    if (lf == std::string_view::npos) lf = text.size();
    const std::string_view line = text.substr(at, lf - at);
    at = lf + 1;
    if (index == 0) {
      r.echo = line;
    } else if (index == 1) {
      if (line.size() != 3 || checksum(line.substr(0, 2)) != line[2]) {
        why = "bad status line '" + std::string(line) + "'";
        return std::nullopt;
      }
      r.status = line.substr(0, 2);
    } else if (parameter_lines) {
      if (line.size() < 3 || line[line.size() - 2] != ';' || checksum(line.substr(0, line.size() - 2)) != line.back()) {
        why = "bad checksum in line " + std::to_string(index + 1);
        return std::nullopt;
      }
      r.lines.push_back(line.substr(0, line.size() - 2));
    } else {
      if (line.size() < 2 || checksum(line.substr(0, line.size() - 1)) != line.back()) {
        why = "bad checksum in line " + std::to_string(index + 1);
        return std::nullopt;
      }
      r.lines.push_back(line.substr(0, line.size() - 1));
    }
    ++index;
  }
  if (index < 2) {
    why = "no status line";
    return std::nullopt;
  }
  return r;
}

std::optional<std::string_view> parameter_value(const std::vector<std::string_view>& lines, std::string_view key) {
  for (const std::string_view l : lines)
    if (l.size() > key.size() && l.substr(0, key.size()) == key && l[key.size()] == ':') return l.substr(key.size() + 1);
  return std::nullopt;
}

std::optional<Parameters> parse_parameters(const std::vector<std::string_view>& lines, std::string& why) {
  Parameters p;
  const auto number = [&](std::string_view key, int& out, bool required) {
    const auto v = parameter_value(lines, key);
    if (!v) {
      if (required) why = "PP without " + std::string(key);
      return !required;
    }
    if (!digits(*v, out)) {
      why = "PP " + std::string(key) + " not a number: '" + std::string(*v) + "'";
      return false;
    }
    return true;
  };
  if (!number("DMIN", p.dmin_mm, true) || !number("DMAX", p.dmax_mm, true) || !number("ARES", p.ares, true) ||
      !number("AMIN", p.amin, true) || !number("AMAX", p.amax, true) || !number("AFRT", p.afrt, true) ||
      !number("SCAN", p.scan_rpm, false))
    return std::nullopt;
  if (p.ares <= 0 || p.amin > p.amax || p.amax > kMaxStep || p.dmax_mm <= p.dmin_mm) {
    why = "PP values inconsistent (ARES " + std::to_string(p.ares) + ", AMIN " + std::to_string(p.amin) + ", AMAX " +
          std::to_string(p.amax) + ", DMIN " + std::to_string(p.dmin_mm) + ", DMAX " + std::to_string(p.dmax_mm) + ")";
    return std::nullopt;
  }
  if (const auto m = parameter_value(lines, "MODL")) p.model = std::string(*m);
  return p;
}

bool decode_scan(const Reply& reply, ScanData& out, std::string& why) {
  const auto echo = parse_scan_command(reply.echo);
  if (!echo) {
    why = "not an MD/ME echo: '" + std::string(reply.echo.substr(0, kMaxEchoBytes)) + "'";
    return false;
  }
  if (reply.lines.empty() || reply.lines[0].size() != 4) {
    why = "no timestamp line";
    return false;
  }
  const auto stamp = decode_chars(reply.lines[0]);
  if (!stamp) {
    why = "timestamp not encoded";
    return false;
  }
  out.echo = *echo;
  out.timestamp_ms = *stamp;
  const std::size_t per_value = echo->intensities ? 6 : 3;
  const auto values = static_cast<std::size_t>(scan_values(*echo));
  std::size_t chars = 0;
  for (std::size_t i = 1; i < reply.lines.size(); ++i) {
    const std::size_t n = reply.lines[i].size();
    if (n == 0 || n > kMaxDataChars || (i + 1 < reply.lines.size() && n != kMaxDataChars)) {
      why = "data line " + std::to_string(i) + " has " + std::to_string(n) + " characters";
      return false;
    }
    chars += n;
  }
  if (chars != values * per_value) {
    why = std::to_string(chars) + " data characters, the echo asks for " + std::to_string(values) + " values (" +
          std::to_string(values * per_value) + ")";
    return false;
  }
  out.ranges_mm.clear();
  out.intensities.clear();
  out.ranges_mm.reserve(values);
  if (echo->intensities) out.intensities.reserve(values);
  // Values run on across lines: accumulate 3 characters at a time.
  std::uint32_t v = 0;
  int k = 0;
  bool range_next = true;
  for (std::size_t i = 1; i < reply.lines.size(); ++i) {
    for (const char c : reply.lines[i]) {
      if (c < kFirstChar || c > kLastChar) {
        why = "data character outside the encoding";
        return false;
      }
      v = (v << 6) | static_cast<std::uint32_t>(c - kFirstChar);
      if (++k < 3) continue;
      (range_next ? out.ranges_mm : out.intensities).push_back(v);
      if (echo->intensities) range_next = !range_next;
      v = 0;
      k = 0;
    }
  }
  return true;
}

// ---- device side

std::string format_reply(std::string_view echo, std::string_view status, const std::vector<std::string>& lines) {
  std::string out(echo);
  out.push_back('\n');
  out += with_checksum(status);
  out.push_back('\n');
  for (const std::string& l : lines) {
    out += l;
    out.push_back('\n');
  }
  out.push_back('\n');
  return out;
}

std::string parameter_line(std::string_view key, std::string_view value) {
  std::string s(key);
  s.push_back(':');
  s.append(value);
  const char sum = checksum(s);
  s.push_back(';');
  s.push_back(sum);
  return s;
}

std::string format_scan(const ScanCommand& echo, std::uint32_t timestamp_ms, const std::vector<std::uint32_t>& ranges_mm,
                        const std::vector<std::uint32_t>& intensities) {
  std::string data;
  data.reserve(ranges_mm.size() * (echo.intensities ? 6 : 3));
  for (std::size_t i = 0; i < ranges_mm.size(); ++i) {
    encode_chars(ranges_mm[i], 3, data);
    if (echo.intensities) encode_chars(i < intensities.size() ? intensities[i] : 0, 3, data);
  }
  std::string cmd = format_scan_command(echo);
  cmd.pop_back();  // the LF
  std::string out = cmd + "\n" + with_checksum("99") + "\n";
  std::string ts;
  encode_chars(timestamp_ms & 0xFFFFFF, 4, ts);
  out += with_checksum(ts);
  out.push_back('\n');
  for (std::size_t at = 0; at < data.size(); at += kMaxDataChars) {
    const std::string_view chunk = std::string_view(data).substr(at, kMaxDataChars);
    out.append(chunk);
    out.push_back(checksum(chunk));
    out.push_back('\n');
  }
  out.push_back('\n');
  return out;
}

}  // namespace ssm::core::devices::scip2
