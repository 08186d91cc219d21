#include "ssm/core/devices/cola_b.hpp"

#include <bit>
#include <cmath>
#include <cstdio>

// CoLa-B scan telegrams and messages (field list: docs/scanners/cola.md).
namespace ssm::core::inline devices::colab {

namespace {

using cola::ParseError;

// Reads big-endian fields in order; the first failure is remembered and
// later reads are no-ops returning 0.
class Reader {
 public:
  explicit Reader(std::string_view bytes) : b_(bytes) {}

  bool failed() const { return !error_.empty(); }
  const std::string& error() const { return error_; }
  std::size_t remaining() const { return b_.size() - pos_; }
  void fail(std::string what) {
    if (error_.empty()) error_ = std::move(what);
  }

  std::uint32_t uint(std::size_t width, const char* what) {
    if (failed()) return 0;
    if (remaining() < width) {
      fail(std::string("truncated: missing ") + what);
      return 0;
    }
    std::uint32_t v = 0;
    for (std::size_t i = 0; i < width; ++i) v = (v << 8) | static_cast<std::uint8_t>(b_[pos_ + i]);
    pos_ += width;
    return v;
  }
  std::uint32_t u8(const char* what) { return uint(1, what); }
  std::uint32_t u16(const char* what) { return uint(2, what); }
  std::uint32_t u32(const char* what) { return uint(4, what); }
  std::int32_t i32(const char* what) { return static_cast<std::int32_t>(uint(4, what)); }
  float f32(const char* what) {
    const float f = std::bit_cast<float>(uint(4, what));
    if (!failed() && !std::isfinite(f)) fail(std::string(what) + ": not a finite 32-bit float");
    return f;
  }
  std::string_view bytes(std::size_t n, const char* what) {
    if (failed()) return {};
    if (remaining() < n) {
      fail(std::string("truncated: ") + what + " needs " + std::to_string(n) + " bytes, " +
           std::to_string(remaining()) + " left");
      return {};
    }
    const std::string_view out = b_.substr(pos_, n);
    pos_ += n;
    return out;
  }
  // A uint16 count within `limit` whose items (at least `min_item_bytes`
  // each) fit in what is left: a count is never trusted.
  std::uint32_t count(const char* what, std::uint32_t limit, std::size_t min_item_bytes) {
    const std::uint32_t n = u16(what);
    if (failed()) return 0;
    if (n > limit) {
      fail(std::string(what) + ": " + std::to_string(n) + " exceeds limit " + std::to_string(limit));
      return 0;
    }
    if (static_cast<std::size_t>(n) * min_item_bytes > remaining()) {
      fail(std::string(what) + ": " + std::to_string(n) + " announced but only " + std::to_string(remaining()) +
           " bytes left");
      return 0;
    }
    return n;
  }
  bool flag(const char* what) {
    const std::uint32_t v = u16(what);
    if (!failed() && v > 1) fail(std::string(what) + ": flag must be 0 or 1, got " + std::to_string(v));
    return v == 1;
  }
  std::string counted_string(const char* what) {
    const std::uint32_t len = u16(what);
    if (!failed() && len > cola::kMaxStringBytes)
      fail(std::string(what) + ": length " + std::to_string(len) + " exceeds limit");
    return std::string(bytes(len, what));
  }

 private:
  std::string_view b_;
  std::size_t pos_ = 0;
  std::string error_;
};

// Name (5 characters), scale, offset, start angle, step, count, values.
constexpr std::size_t kChannelHeaderBytes = 5 + 4 + 4 + 4 + 2 + 2;

cola::Channel read_channel(Reader& r, bool sixteen_bit) {
  cola::Channel ch;
  ch.name = std::string(r.bytes(5, "channel name"));
  if (r.failed()) return ch;
  for (const char c : ch.name)
    if (c < '0' || c > 'Z') r.fail("channel name: unexpected bytes");
  const std::string& n = ch.name;
  ch.scale = r.f32((n + " scale factor").c_str());
  ch.offset = r.f32((n + " offset").c_str());
  ch.start_angle = r.i32((n + " start angle").c_str());
  ch.step = r.u16((n + " angular step").c_str());
  const std::uint32_t count = r.count((n + " value count").c_str(), cola::kMaxValues, sixteen_bit ? 2 : 1);
  if (r.failed()) return ch;
  // count() checked that the values are there: read them in one pass.
  const std::string_view raw = r.bytes(static_cast<std::size_t>(count) * (sixteen_bit ? 2 : 1), "values");
  const auto* b = reinterpret_cast<const std::uint8_t*>(raw.data());
  ch.values.resize(count);
  if (sixteen_bit) {
    for (std::uint32_t i = 0; i < count; ++i) ch.values[i] = static_cast<std::uint32_t>(b[2 * i] << 8 | b[2 * i + 1]);
  } else {
    for (std::uint32_t i = 0; i < count; ++i) ch.values[i] = b[i];
  }
  if (!r.failed() && ch.scale <= 0.0f) r.fail(n + " scale factor must be > 0");
  return ch;
}

std::variant<cola::ScanTelegram, ParseError> parse_scan(std::string_view command, std::string_view args) {
  Reader r(args);
  cola::ScanTelegram t;
  t.command = std::string(command);
  t.version = r.u16("version");
  t.device_number = r.u16("device number");
  t.serial = r.u32("serial number");
  t.status1 = r.u8("device status 1");
  t.status2 = r.u8("device status 2");
  t.telegram_counter = r.u16("telegram counter");
  t.scan_counter = r.u16("scan counter");
  t.time_since_startup_us = r.u32("time since start-up");
  t.time_of_transmission_us = r.u32("time of transmission");
  t.inputs1 = r.u8("digital inputs 1");
  t.inputs2 = r.u8("digital inputs 2");
  t.outputs1 = r.u8("digital outputs 1");
  t.outputs2 = r.u8("digital outputs 2");
  t.reserved = r.u16("reserved");
  t.scan_frequency = r.u32("scan frequency");
  t.measurement_frequency = r.u32("measurement frequency");
  const std::uint32_t nenc = r.count("encoder count", cola::kMaxEncoders, 6);
  for (std::uint32_t i = 0; i < nenc; ++i) {
    cola::Encoder e;
    e.position = r.u32("encoder position");
    e.speed = r.u16("encoder speed");
    t.encoders.push_back(e);
  }
  const std::uint32_t n16 = r.count("16-bit channel count", cola::kMaxChannels, kChannelHeaderBytes);
  for (std::uint32_t i = 0; i < n16 && !r.failed(); ++i) t.channels16.push_back(read_channel(r, true));
  const std::uint32_t n8 = r.count("8-bit channel count", cola::kMaxChannels, kChannelHeaderBytes);
  for (std::uint32_t i = 0; i < n8 && !r.failed(); ++i) t.channels8.push_back(read_channel(r, false));
  if (r.flag("position flag")) {
    std::vector<std::uint32_t> pos;
    for (int i = 0; i < 6; ++i) pos.push_back(r.u32("position value"));
    pos.push_back(r.u8("rotation type"));
    pos.push_back(r.u8("transmit name flag"));
    t.position = std::move(pos);
  }
  if (r.flag("name flag")) t.device_name = r.counted_string("name");
  if (r.flag("comment flag")) t.comment = r.counted_string("comment");
  if (r.flag("time flag")) {
    cola::DeviceTime dt;
    dt.year = r.u16("year");
    dt.month = r.u8("month");
    dt.day = r.u8("day");
    dt.hour = r.u8("hour");
    dt.minute = r.u8("minute");
    dt.second = r.u8("second");
    dt.microsecond = r.u32("microsecond");
    t.time = dt;
  }
  if (r.flag("event flag")) {
    cola::EventInfo ev;
    ev.type = std::string(r.bytes(4, "event type"));
    ev.encoder_position = r.u32("event encoder position");
    ev.time_us = r.u32("event time");
    ev.angle = r.i32("event angle");
    t.event = std::move(ev);
  }
  if (r.failed()) return ParseError{r.error()};
  if (r.remaining() != 0) return ParseError{std::to_string(r.remaining()) + " unexpected trailing bytes"};
  if (t.scan_frequency == 0) return ParseError{"scan frequency is 0"};
  return t;
}

void put(std::string& s, std::uint32_t v, std::size_t width) {
  for (std::size_t i = width; i-- > 0;) s.push_back(static_cast<char>((v >> (8 * i)) & 0xFFu));
}
void put_f32(std::string& s, float v) { put(s, std::bit_cast<std::uint32_t>(v), 4); }
void put_string(std::string& s, const std::string& v) {
  put(s, static_cast<std::uint32_t>(v.size()), 2);
  s += v;
}
void put_channel(std::string& s, const cola::Channel& ch, bool sixteen_bit) {
  std::string name = ch.name.substr(0, 5);
  name.resize(5, ' ');
  s += name;
  put_f32(s, ch.scale);
  put_f32(s, ch.offset);
  put(s, static_cast<std::uint32_t>(ch.start_angle), 4);
  put(s, ch.step, 2);
  put(s, static_cast<std::uint32_t>(ch.values.size()), 2);
  for (const auto v : ch.values) put(s, v, sixteen_bit ? 2 : 1);
}

std::string hex_bytes(std::string_view b) {
  std::string out;
  char buf[4];
  for (const char c : b) {
    std::snprintf(buf, sizeof buf, "%02X", static_cast<unsigned>(static_cast<std::uint8_t>(c)));
    out += buf;
  }
  return out;
}

std::string message(std::string_view kind, std::string_view name, std::string_view args = {}) {
  return Message{std::string(kind), std::string(name), std::string(args)}.payload();
}

}  // namespace

std::uint8_t checksum(std::string_view payload) {
  std::uint8_t x = 0;
  for (const char c : payload) x ^= static_cast<std::uint8_t>(c);
  return x;
}

std::string frame(std::string_view payload) {
  std::string out;
  out.reserve(kHeaderBytes + payload.size() + 1);
  out += kMarker;
  put(out, static_cast<std::uint32_t>(payload.size()), 4);
  out += payload;
  out.push_back(static_cast<char>(checksum(payload)));
  return out;
}

std::string Message::payload() const {
  std::string out = kind;
  if (!name.empty()) {
    out += ' ';
    out += name;
    if (!args.empty()) out += ' ';
  }
  out += args;
  return out;
}

std::string Message::text() const {
  std::string out = kind;
  for (const std::string& part : {name, hex_bytes(args)}) {
    if (part.empty()) continue;
    out += ' ';
    out += part;
  }
  return out;
}

Parsed parse_payload(std::string_view payload) {
  if (payload.size() < kMinPayloadBytes) return ParseError{"payload shorter than a command"};
  Message m;
  m.kind = std::string(payload.substr(0, 3));
  if (m.kind[0] != 's') return ParseError{"not a CoLa command: '" + hex_bytes(payload.substr(0, 3)) + "'"};
  if (m.kind == "sFA") {  // sFA + uint16 error code, no name
    m.args = std::string(payload.substr(3));
    return m;
  }
  if (payload.size() < 5 || payload[3] != ' ') return ParseError{m.kind + ": no name after the command"};
  const std::string_view rest = payload.substr(4);
  const std::size_t space = rest.find(' ');
  m.name = std::string(rest.substr(0, space));
  if (space != std::string_view::npos) m.args = std::string(rest.substr(space + 1));
  if ((m.kind == "sSN" || m.kind == "sRA") && m.name == "LMDscandata" && m.args.size() > 1) {
    auto scan = parse_scan(m.kind, m.args);
    if (auto* err = std::get_if<ParseError>(&scan)) return std::move(*err);
    return std::move(std::get<cola::ScanTelegram>(scan));
  }
  return m;
}

std::string encode_scan(const cola::ScanTelegram& t) {
  std::size_t values = 0;
  for (const auto& ch : t.channels16) values += 2 * ch.values.size();
  for (const auto& ch : t.channels8) values += ch.values.size();
  std::string s;
  s.reserve(128 + values);
  s += t.command;
  s += " LMDscandata ";
  put(s, t.version, 2);
  put(s, t.device_number, 2);
  put(s, t.serial, 4);
  put(s, t.status1, 1);
  put(s, t.status2, 1);
  put(s, t.telegram_counter, 2);
  put(s, t.scan_counter, 2);
  put(s, t.time_since_startup_us, 4);
  put(s, t.time_of_transmission_us, 4);
  put(s, t.inputs1, 1);
  put(s, t.inputs2, 1);
  put(s, t.outputs1, 1);
  put(s, t.outputs2, 1);
  put(s, t.reserved, 2);
  put(s, t.scan_frequency, 4);
  put(s, t.measurement_frequency, 4);
  put(s, static_cast<std::uint32_t>(t.encoders.size()), 2);
  for (const auto& e : t.encoders) {
    put(s, e.position, 4);
    put(s, e.speed, 2);
  }
  put(s, static_cast<std::uint32_t>(t.channels16.size()), 2);
  for (const auto& ch : t.channels16) put_channel(s, ch, true);
  put(s, static_cast<std::uint32_t>(t.channels8.size()), 2);
  for (const auto& ch : t.channels8) put_channel(s, ch, false);
  put(s, t.position ? 1 : 0, 2);
  if (t.position) {
    for (std::size_t i = 0; i < cola::kPositionValues; ++i) {
      const std::uint32_t v = i < t.position->size() ? (*t.position)[i] : 0;
      put(s, v, i < 6 ? 4 : 1);
    }
  }
  put(s, t.device_name ? 1 : 0, 2);
  if (t.device_name) put_string(s, *t.device_name);
  put(s, t.comment ? 1 : 0, 2);
  if (t.comment) put_string(s, *t.comment);
  put(s, t.time ? 1 : 0, 2);
  if (t.time) {
    put(s, t.time->year, 2);
    for (const std::uint32_t v : {t.time->month, t.time->day, t.time->hour, t.time->minute, t.time->second})
      put(s, v, 1);
    put(s, t.time->microsecond, 4);
  }
  put(s, t.event ? 1 : 0, 2);
  if (t.event) {
    std::string type = t.event->type.substr(0, 4);
    type.resize(4, ' ');
    s += type;
    put(s, t.event->encoder_position, 4);
    put(s, t.event->time_us, 4);
    put(s, static_cast<std::uint32_t>(t.event->angle), 4);
  }
  return s;
}

std::string set_access_mode_request(std::uint8_t level, std::uint32_t password_hash) {
  std::string args;
  put(args, level, 1);
  put(args, password_hash, 4);
  return message("sMN", "SetAccessMode", args);
}
std::string scandata_request(bool on) { return message("sEN", "LMDscandata", on ? std::string_view("\x01", 1) : std::string_view("\x00", 1)); }
std::string run_request() { return message("sMN", "Run"); }
std::string scan_config_request() { return message("sRN", "LMPscancfg"); }
std::string device_state_request() { return message("sRN", "SCdevicestate"); }

std::variant<ScanConfig, cola::ParseError> parse_scan_config(std::string_view args) {
  Reader r(args);
  ScanConfig c;
  c.scan_frequency = r.u32("scan frequency");
  const std::uint32_t n = r.count("sector count", kMaxSectors, 12);
  for (std::uint32_t i = 0; i < n; ++i) {
    ScanSector sec;
    sec.resolution = r.u32("angular resolution");
    sec.start_angle = r.i32("start angle");
    sec.stop_angle = r.i32("stop angle");
    c.sectors.push_back(sec);
  }
  if (r.failed()) return ParseError{r.error()};
  if (r.remaining() != 0) return ParseError{std::to_string(r.remaining()) + " unexpected trailing bytes"};
  return c;
}

std::string encode_scan_config(const ScanConfig& c) {
  std::string s;
  put(s, c.scan_frequency, 4);
  put(s, static_cast<std::uint32_t>(c.sectors.size()), 2);
  for (const auto& sec : c.sectors) {
    put(s, sec.resolution, 4);
    put(s, static_cast<std::uint32_t>(sec.start_angle), 4);
    put(s, static_cast<std::uint32_t>(sec.stop_angle), 4);
  }
  return s;
}

std::optional<std::uint16_t> error_code(const Message& m) {
  if (m.kind != "sFA" || m.args.size() != 2) return std::nullopt;
  return static_cast<std::uint16_t>((static_cast<std::uint8_t>(m.args[0]) << 8) | static_cast<std::uint8_t>(m.args[1]));
}

}  // namespace ssm::core::devices::colab
