#include "ssm/core/devices/cola_a.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace ssm::core::inline devices::cola {

namespace {

std::vector<std::string_view> tokenize(std::string_view body) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < body.size()) {
    while (i < body.size() && body[i] == ' ') ++i;
    const std::size_t start = i;
    while (i < body.size() && body[i] != ' ') ++i;
    if (i > start) out.push_back(body.substr(start, i - start));
  }
  return out;
}

// Reads tokens in order; the first failure is remembered and later reads are no-ops.
class Cursor {
 public:
  explicit Cursor(std::string_view body) : body_(body), tokens_(tokenize(body)) {}

  bool failed() const { return !error_.empty(); }
  const std::string& error() const { return error_; }
  std::size_t remaining() const { return tokens_.size() - pos_; }
  void fail(std::string what) {
    if (error_.empty()) error_ = std::move(what);
  }

  std::string_view token(const char* what) {
    if (failed()) return {};
    if (pos_ >= tokens_.size()) {
      fail(std::string("truncated: missing ") + what);
      return {};
    }
    return tokens_[pos_++];
  }
  std::uint32_t hex(const char* what) {
    const std::string_view t = token(what);
    if (failed()) return 0;
    const auto v = parse_hex_u32(t);
    if (!v) {
      fail(std::string(what) + ": not a hex number: '" + std::string(t.substr(0, 16)) + "'");
      return 0;
    }
    return *v;
  }
  float real(const char* what) {
    const std::string_view t = token(what);
    if (failed()) return 0.0f;
    const auto v = hex_to_float(t);
    if (!v) {
      fail(std::string(what) + ": not a finite 32-bit float in hex: '" + std::string(t.substr(0, 16)) + "'");
      return 0.0f;
    }
    return *v;
  }
  // A count that must not exceed `limit`, and whose items (each `per_item`
  // tokens) must fit in what is left: a length is never trusted.
  std::uint32_t count(const char* what, std::uint32_t limit, std::size_t per_item) {
    const std::uint32_t n = hex(what);
    if (failed()) return 0;
    if (n > limit) {
      fail(std::string(what) + ": " + std::to_string(n) + " exceeds limit " + std::to_string(limit));
      return 0;
    }
    if (static_cast<std::size_t>(n) * per_item > remaining()) {
      fail(std::string(what) + ": " + std::to_string(n) + " announced but only " +
           std::to_string(remaining()) + " tokens left");
      return 0;
    }
    return n;
  }
  // A length-prefixed string (device name, comment): exactly `len` bytes
  // after the length token and its one separator, spaces included, followed
  // by a separator or the end. Tokens inside it are skipped.
  std::string_view counted_string(const char* what, std::uint32_t len) {
    if (failed()) return {};
    if (pos_ == 0) {
      fail(std::string(what) + ": no length before it");
      return {};
    }
    const std::string_view prev = tokens_[pos_ - 1];
    const std::size_t start = static_cast<std::size_t>(prev.data() + prev.size() - body_.data()) + 1;
    if (len == 0) return {};
    if (start > body_.size() || body_.size() - start < len) {
      fail(std::string("truncated: ") + what + " has length " + std::to_string(len) + " but only " +
           std::to_string(start > body_.size() ? 0 : body_.size() - start) + " bytes left");
      return {};
    }
    const std::size_t end = start + len;
    if (end < body_.size() && body_[end] != ' ') {
      fail(std::string(what) + ": length " + std::to_string(len) + " ends inside a token");
      return {};
    }
    while (pos_ < tokens_.size() && static_cast<std::size_t>(tokens_[pos_].data() - body_.data()) < end) ++pos_;
    return body_.substr(start, len);
  }
  bool flag(const char* what) {
    const std::uint32_t v = hex(what);
    if (!failed() && v > 1) fail(std::string(what) + ": flag must be 0 or 1, got " + std::to_string(v));
    return v == 1;
  }

 private:
  std::string_view body_;
  std::vector<std::string_view> tokens_;
  std::size_t pos_ = 0;
  std::string error_;
};

Channel read_channel(Cursor& c, bool sixteen_bit) {
  Channel ch;
  ch.name = std::string(c.token("channel name"));
  if (c.failed()) return ch;
  if (ch.name.size() < 4 || ch.name.size() > 8) c.fail("channel name: unexpected '" + ch.name.substr(0, 16) + "'");
  const std::string n = ch.name;
  ch.scale = c.real((n + " scale factor").c_str());
  ch.offset = c.real((n + " offset").c_str());
  ch.start_angle = static_cast<std::int32_t>(c.hex((n + " start angle").c_str()));
  ch.step = c.hex((n + " angular step").c_str());
  const std::uint32_t count = c.count((n + " value count").c_str(), kMaxValues, 1);
  if (c.failed()) return ch;
  const std::uint32_t max_value = sixteen_bit ? 0xFFFFu : 0xFFu;
  ch.values.reserve(count);
  for (std::uint32_t i = 0; i < count && !c.failed(); ++i) {
    const std::uint32_t v = c.hex((n + " value").c_str());
    if (!c.failed() && v > max_value) c.fail(n + " value " + std::to_string(i) + " out of range");
    ch.values.push_back(v);
  }
  if (!c.failed() && ch.scale <= 0.0f) c.fail(n + " scale factor must be > 0");
  return ch;
}

}  // namespace

const Channel* ScanTelegram::find16(std::string_view name) const {
  for (const auto& ch : channels16)
    if (ch.name == name) return &ch;
  return nullptr;
}

std::optional<std::uint32_t> parse_hex_u32(std::string_view token) {
  if (token.empty() || token.size() > 8) return std::nullopt;
  std::uint32_t v = 0;
  for (const char ch : token) {
    std::uint32_t d;
    if (ch >= '0' && ch <= '9') d = static_cast<std::uint32_t>(ch - '0');
    else if (ch >= 'A' && ch <= 'F') d = static_cast<std::uint32_t>(ch - 'A' + 10);
    else if (ch >= 'a' && ch <= 'f') d = static_cast<std::uint32_t>(ch - 'a' + 10);
    else return std::nullopt;
    v = (v << 4) | d;
  }
  return v;
}

std::string float_to_hex(float v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%08X", std::bit_cast<std::uint32_t>(v));
  return buf;
}

std::optional<float> hex_to_float(std::string_view token) {
  if (token.size() != 8 && token != "0") return std::nullopt;
  const auto bits = parse_hex_u32(token);
  if (!bits) return std::nullopt;
  const float f = std::bit_cast<float>(*bits);
  if (!std::isfinite(f)) return std::nullopt;
  return f;
}

Parsed parse_telegram(std::string_view body) {
  Cursor c(body);
  const std::string_view cmd = c.token("command");
  if (c.failed()) return ParseError{"empty telegram"};
  const std::string_view what = c.token("command name");
  if (c.failed() || what != "LMDscandata" || (cmd != "sSN" && cmd != "sRA")) return OtherTelegram{std::string(body)};
  // "sSN LMDscandata" alone is not scan data; neither is the short answer to sEN.
  if (c.remaining() <= 2) return OtherTelegram{std::string(body)};

  ScanTelegram t;
  t.command = std::string(cmd);
  t.version = c.hex("version");
  t.device_number = c.hex("device number");
  t.serial = c.hex("serial number");
  t.status1 = c.hex("device status 1");
  t.status2 = c.hex("device status 2");
  t.telegram_counter = c.hex("telegram counter");
  t.scan_counter = c.hex("scan counter");
  t.time_since_startup_us = c.hex("time since start-up");
  t.time_of_transmission_us = c.hex("time of transmission");
  t.inputs1 = c.hex("digital inputs 1");
  t.inputs2 = c.hex("digital inputs 2");
  t.outputs1 = c.hex("digital outputs 1");
  t.outputs2 = c.hex("digital outputs 2");
  t.reserved = c.hex("reserved");
  t.scan_frequency = c.hex("scan frequency");
  t.measurement_frequency = c.hex("measurement frequency");
  const std::uint32_t nenc = c.count("encoder count", kMaxEncoders, 2);
  for (std::uint32_t i = 0; i < nenc && !c.failed(); ++i) {
    Encoder e;
    e.position = c.hex("encoder position");
    e.speed = c.hex("encoder speed");
    t.encoders.push_back(e);
  }
  // Each channel block has at least 6 tokens before its values.
  const std::uint32_t n16 = c.count("16-bit channel count", kMaxChannels, 6);
  for (std::uint32_t i = 0; i < n16 && !c.failed(); ++i) t.channels16.push_back(read_channel(c, true));
  const std::uint32_t n8 = c.count("8-bit channel count", kMaxChannels, 6);
  for (std::uint32_t i = 0; i < n8 && !c.failed(); ++i) t.channels8.push_back(read_channel(c, false));
  if (c.flag("position flag")) {
    std::vector<std::uint32_t> pos;
    for (std::size_t i = 0; i < kPositionValues && !c.failed(); ++i) pos.push_back(c.hex("position value"));
    t.position = pos;
  }
  // Name and comment are read by their length: a factory-default LMS1xx
  // sends "1 B not defined" (11 characters, one space).
  if (c.flag("name flag")) {
    const std::uint32_t len = c.hex("name length");
    if (!c.failed() && len > kMaxStringBytes) c.fail("name length " + std::to_string(len) + " exceeds limit");
    t.device_name = std::string(c.counted_string("name", len));
  }
  if (c.flag("comment flag")) {
    const std::uint32_t len = c.hex("comment length");
    if (!c.failed() && len > kMaxStringBytes) c.fail("comment length " + std::to_string(len) + " exceeds limit");
    t.comment = std::string(c.counted_string("comment", len));
  }
  if (c.flag("time flag")) {
    DeviceTime dt;
    dt.year = c.hex("year");
    dt.month = c.hex("month");
    dt.day = c.hex("day");
    dt.hour = c.hex("hour");
    dt.minute = c.hex("minute");
    dt.second = c.hex("second");
    dt.microsecond = c.hex("microsecond");
    t.time = dt;
  }
  // Newer firmware appends an event-info flag; only "no event" is accepted.
  if (!c.failed() && c.remaining() == 1) {
    if (c.flag("event flag")) c.fail("event info blocks are not supported");
  }
  if (c.failed()) return ParseError{c.error()};
  if (c.remaining() != 0) return ParseError{std::to_string(c.remaining()) + " unexpected trailing tokens"};
  if (t.scan_frequency == 0) return ParseError{"scan frequency is 0"};
  return t;
}

std::string frame(std::string_view body) {
  std::string out;
  out.reserve(body.size() + 2);
  out.push_back(kStx);
  out.append(body);
  out.push_back(kEtx);
  return out;
}

namespace {
void put_hex(std::string& s, std::uint32_t v) {
  char buf[12];
  const int n = std::snprintf(buf, sizeof buf, " %X", v);
  s.append(buf, static_cast<std::size_t>(n));
}
void put_channel(std::string& s, const Channel& ch) {
  s += ' ';
  s += ch.name;
  s += ' ';
  s += float_to_hex(ch.scale);
  s += ' ';
  s += float_to_hex(ch.offset);
  put_hex(s, static_cast<std::uint32_t>(ch.start_angle));
  put_hex(s, ch.step);
  put_hex(s, static_cast<std::uint32_t>(ch.values.size()));
  for (const auto v : ch.values) put_hex(s, v);
}
}  // namespace

std::string format_telegram(const ScanTelegram& t) {
  std::string s;
  std::size_t values = 0;
  for (const auto& ch : t.channels16) values += ch.values.size();
  for (const auto& ch : t.channels8) values += ch.values.size();
  s.reserve(200 + 5 * values);
  s.push_back(kStx);
  s += t.command;
  s += " LMDscandata";
  for (const std::uint32_t v : {t.version, t.device_number, t.serial, t.status1, t.status2, t.telegram_counter,
                                t.scan_counter, t.time_since_startup_us, t.time_of_transmission_us, t.inputs1,
                                t.inputs2, t.outputs1, t.outputs2, t.reserved, t.scan_frequency,
                                t.measurement_frequency})
    put_hex(s, v);
  put_hex(s, static_cast<std::uint32_t>(t.encoders.size()));
  for (const auto& e : t.encoders) {
    put_hex(s, e.position);
    put_hex(s, e.speed);
  }
  put_hex(s, static_cast<std::uint32_t>(t.channels16.size()));
  for (const auto& ch : t.channels16) put_channel(s, ch);
  put_hex(s, static_cast<std::uint32_t>(t.channels8.size()));
  for (const auto& ch : t.channels8) put_channel(s, ch);
  put_hex(s, t.position ? 1 : 0);
  if (t.position)
    for (const auto v : *t.position) put_hex(s, v);
  put_hex(s, t.device_name ? 1 : 0);
  if (t.device_name) {
    put_hex(s, static_cast<std::uint32_t>(t.device_name->size()));
    s += ' ';
    s += *t.device_name;
  }
  put_hex(s, t.comment ? 1 : 0);
  if (t.comment) {
    put_hex(s, static_cast<std::uint32_t>(t.comment->size()));
    s += ' ';
    s += *t.comment;
  }
  put_hex(s, t.time ? 1 : 0);
  if (t.time)
    for (const std::uint32_t v : {t.time->year, t.time->month, t.time->day, t.time->hour, t.time->minute,
                                  t.time->second, t.time->microsecond})
      put_hex(s, v);
  put_hex(s, 0);  // no event info
  s.push_back(kEtx);
  return s;
}

void Framer::feed(std::string_view bytes) {
  for (const char ch : bytes) {
    if (ch == kStx) {
      if (in_telegram_ && !skipping_oversized_) ++truncated_;
      in_telegram_ = true;
      skipping_oversized_ = false;
      current_.clear();
      continue;
    }
    if (!in_telegram_) {
      ++garbage_bytes_;
      continue;
    }
    if (ch == kEtx) {
      if (!skipping_oversized_) ready_.push_back(std::move(current_));
      current_.clear();
      in_telegram_ = false;
      skipping_oversized_ = false;
      continue;
    }
    if (skipping_oversized_) continue;
    if (current_.size() >= kMaxTelegramBytes) {
      ++oversized_;
      skipping_oversized_ = true;
      current_.clear();
      current_.shrink_to_fit();
      continue;
    }
    current_.push_back(ch);
  }
}

std::optional<std::string> Framer::next() {
  if (ready_pos_ >= ready_.size()) {
    ready_.clear();
    ready_pos_ = 0;
    return std::nullopt;
  }
  return std::move(ready_[ready_pos_++]);
}

void Framer::reset() {
  in_telegram_ = false;
  skipping_oversized_ = false;
  current_.clear();
  ready_.clear();
  ready_pos_ = 0;
}

double frame_angle_rad(std::int32_t cola_angle) {
  return static_cast<double>(static_cast<std::int64_t>(cola_angle) - kFrameToColaAngle) * 1e-4 * std::numbers::pi / 180.0;
}

std::int32_t cola_angle_from_frame_rad(double frame_rad) {
  return static_cast<std::int32_t>(std::llround(frame_rad * 180.0 / std::numbers::pi * 1e4)) + kFrameToColaAngle;
}

std::variant<DecodedScan, ParseError> decode_scan(const ScanTelegram& t) {
  const Channel* dist = t.find16("DIST1");
  if (!dist) return ParseError{"no DIST1 channel"};
  if (dist->values.empty()) return ParseError{"DIST1 has no values"};
  if (dist->step == 0) return ParseError{"DIST1 angular step is 0"};
  DecodedScan s;
  s.scan_counter = t.scan_counter;
  s.telegram_counter = t.telegram_counter;
  s.device_scan_us = t.time_since_startup_us;
  s.device_transmission_us = t.time_of_transmission_us;
  s.angle_min_rad = frame_angle_rad(dist->start_angle);
  s.angle_increment_rad = static_cast<double>(dist->step) * 1e-4 * std::numbers::pi / 180.0;
  // A scan frequency of 0 carries no period; 0 says "unknown" rather than inf.
  s.scan_time_s = t.scan_frequency ? 100.0 / static_cast<double>(t.scan_frequency) : 0.0;
  s.range_max_m = (65535.0 * dist->scale + dist->offset) * 1e-3;
  s.ranges_m.reserve(dist->values.size());
  for (const auto v : dist->values) {
    const double mm = static_cast<double>(v) * dist->scale + dist->offset;
    s.ranges_m.push_back(v == 0 || mm <= 0.0 ? 0.0f : static_cast<float>(mm * 1e-3));
  }
  for (const auto& ch : t.channels16)
    if (ch.name.rfind("DIST", 0) == 0 && ch.name != "DIST1") ++s.extra_echoes;
  const Channel* rssi = t.find16("RSSI1");
  if (!rssi) {
    for (const auto& ch : t.channels8)
      if (ch.name == "RSSI1") rssi = &ch;
  }
  if (rssi) {
    if (rssi->values.size() != dist->values.size())
      return ParseError{"RSSI1 has " + std::to_string(rssi->values.size()) + " values but DIST1 has " +
                        std::to_string(dist->values.size())};
    s.intensities.reserve(rssi->values.size());
    for (const auto v : rssi->values) s.intensities.push_back(static_cast<float>(v * rssi->scale + rssi->offset));
  }
  return s;
}

ScanTelegram emulated_telegram(const EmulatedGeometry& g, const EmulatedScan& s) {
  ScanTelegram t;
  t.serial = g.serial;
  t.telegram_counter = s.counter;
  t.scan_counter = s.counter;
  t.time_since_startup_us = static_cast<std::uint32_t>(s.device_scan_us);  // the 32-bit device counter wraps
  t.time_of_transmission_us = static_cast<std::uint32_t>(s.device_transmission_us);
  t.scan_frequency = static_cast<std::uint32_t>(std::lround(g.rate_hz * 100.0));
  t.measurement_frequency =
      static_cast<std::uint32_t>(std::lround(g.rate_hz * 2.0 * std::numbers::pi / g.resolution_rad / 100.0));
  const std::int32_t start = cola_angle_from_frame_rad(g.angle_min_rad);
  const auto step = static_cast<std::uint32_t>(std::lround(g.resolution_rad * 180.0 / std::numbers::pi * 1e4));
  Channel dist{"DIST1", 1.0f, 0.0f, start, step, {}};
  Channel rssi{"RSSI1", 1.0f, 0.0f, start, step, {}};
  dist.values.reserve(s.ranges_m.size());
  rssi.values.reserve(s.ranges_m.size());
  for (std::size_t i = 0; i < s.ranges_m.size(); ++i) {
    const long mm = std::lround(s.ranges_m[i] * 1000.0);
    dist.values.push_back(static_cast<std::uint32_t>(std::clamp(mm, 0L, 65535L)));
    const float rs = i < s.intensities.size() ? s.intensities[i] : 0.0f;
    rssi.values.push_back(static_cast<std::uint32_t>(std::clamp(std::lround(rs), 0L, 65535L)));
  }
  t.channels16.push_back(std::move(dist));
  t.channels16.push_back(std::move(rssi));
  return t;
}

}  // namespace ssm::core::devices::cola
