#include "ssm/core/devices/robot_line.hpp"

#include <charconv>
#include <cmath>
#include <limits>

namespace ssm::core::inline devices::robot_line {

namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// Strips the terminator ('\n', '\r\n' or none); checks length and that every byte is printable
// ASCII or a space. Returns the reason when the line is refused.
std::string check_line(std::string_view& line) {
  if (!line.empty() && line.back() == '\n') line.remove_suffix(1);
  std::size_t terminator = 1;  // the '\n', whether or not the caller kept it
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1), terminator = 2;
  if (line.size() + terminator > kMaxLineBytes) return "line longer than " + std::to_string(kMaxLineBytes) + " bytes";
  for (std::size_t i = 0; i < line.size(); ++i) {
    const auto c = static_cast<unsigned char>(line[i]);
    if (c < 0x20 || c > 0x7e) return "byte " + std::to_string(c) + " at column " + std::to_string(i + 1) + " is not printable ASCII";
  }
  if (line.find_first_not_of(' ') == std::string_view::npos) return "empty line";
  return {};
}

// Token text for error messages, cut short.
std::string quote(std::string_view token) {
  constexpr std::size_t kMax = 24;
  std::string s(token.substr(0, kMax));
  if (token.size() > kMax) s += "...";
  return "'" + s + "'";
}

// Reads tokens in order; the first failure wins and names the field.
class Fields {
 public:
  explicit Fields(const std::vector<std::string_view>& tokens) : tokens_(tokens) {}
  const std::string& error() const { return error_; }
  bool ok() const { return error_.empty(); }

  std::int64_t integer(const char* name, std::int64_t lo, std::int64_t hi) {
    const std::string_view t = next();
    if (!ok()) return 0;
    const auto v = parse_integer(t);
    if (!v) return fail(name, t, "is not an integer"), 0;
    if (*v < lo || *v > hi) return fail(name, t, "is out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]"), 0;
    return *v;
  }
  double real(const char* name, double lo = -std::numeric_limits<double>::max(),
              double hi = std::numeric_limits<double>::max()) {
    const std::string_view t = next();
    if (!ok()) return 0.0;
    const auto v = parse_real(t);
    if (!v) return fail(name, t, "is not a finite number"), 0.0;
    if (*v < lo || *v > hi) return fail(name, t, "is out of range"), 0.0;
    return *v;
  }
  std::string_view word() { return next(); }
  void fail(const char* name, std::string_view token, const std::string& what) {
    if (ok()) error_ = std::string(name) + " " + quote(token) + " " + what;
  }

 private:
  std::string_view next() { return index_ < tokens_.size() ? tokens_[index_++] : std::string_view{}; }
  const std::vector<std::string_view>& tokens_;
  std::size_t index_ = 1;  // token 0 is the keyword
  std::string error_;
};

std::string count_error(std::string_view keyword, std::size_t got, const std::string& expected) {
  return std::string(keyword) + ": " + std::to_string(got) + " tokens, expected " + expected;
}

Parsed<ControllerLine> parse_hello(const std::vector<std::string_view>& t) {
  if (t.size() != 4) return {std::nullopt, count_error("HELLO", t.size(), "4")};
  Fields f(t);
  Hello h;
  h.version = static_cast<int>(f.integer("version", 0, 1'000'000));
  h.robot_name = std::string(f.word());
  h.njoints = static_cast<int>(f.integer("njoints", 1, kMaxJoints));
  if (!f.ok()) return {std::nullopt, "HELLO: " + f.error()};
  return {ControllerLine{std::move(h)}, {}};
}

Parsed<ControllerLine> parse_state(const std::vector<std::string_view>& t) {
  // STATE seq time x y z roll pitch yaw njoints q1..qn shoulder elbow wrist turns speed override motion
  constexpr std::size_t kFixed = 17;
  if (t.size() < kFixed) return {std::nullopt, count_error("STATE", t.size(), "at least " + std::to_string(kFixed))};
  Fields f(t);
  State s;
  s.seq = f.integer("seq", std::numeric_limits<std::int64_t>::min(), std::numeric_limits<std::int64_t>::max());
  s.time_s = f.real("time_s", -kMaxTimeS, kMaxTimeS);
  static constexpr const char* kPose[] = {"x", "y", "z", "roll", "pitch", "yaw"};
  for (int i = 0; i < 3; ++i) s.tcp_xyz_m[i] = f.real(kPose[i]);
  for (int i = 0; i < 3; ++i) s.tcp_rpy_rad[i] = f.real(kPose[3 + i]);
  const auto n = static_cast<std::size_t>(f.integer("njoints", 1, kMaxJoints));
  if (!f.ok()) return {std::nullopt, "STATE: " + f.error()};
  if (t.size() != kFixed + n)
    return {std::nullopt, count_error("STATE", t.size(), std::to_string(kFixed + n) + " for njoints " + std::to_string(n))};
  s.joints.resize(n);
  for (std::size_t i = 0; i < n; ++i) s.joints[i] = f.real("joint");
  s.shoulder = static_cast<std::int8_t>(f.integer("shoulder", 0, 1));
  s.elbow = static_cast<std::int8_t>(f.integer("elbow", 0, 1));
  s.wrist = static_cast<std::int8_t>(f.integer("wrist", 0, 1));
  s.turns = static_cast<std::int32_t>(f.integer("turns", std::numeric_limits<std::int32_t>::min(),
                                                std::numeric_limits<std::int32_t>::max()));
  s.speed_m_s = f.real("speed", 0.0);
  s.override = f.real("override", 0.0, 1.0);
  const std::string_view motion = f.word();
  if (!f.ok()) return {std::nullopt, "STATE: " + f.error()};
  if (motion == "RUNNING") s.motion = Motion::kRunning;
  else if (motion == "SLOW") s.motion = Motion::kSlow;
  else if (motion == "PAUSED") s.motion = Motion::kPaused;
  else return {std::nullopt, "STATE: motion " + quote(motion) + " is not RUNNING, SLOW or PAUSED"};
  return {ControllerLine{std::move(s)}, {}};
}

Parsed<ControllerLine> parse_ack(const std::vector<std::string_view>& t) {
  if (t.size() < 3) return {std::nullopt, count_error("ACK", t.size(), "at least 3")};
  Fields f(t);
  Ack a;
  a.seq = f.integer("seq", std::numeric_limits<std::int64_t>::min(), std::numeric_limits<std::int64_t>::max());
  if (!f.ok()) return {std::nullopt, "ACK: " + f.error()};
  if (t[2] == "OK") a.ok = true;
  else if (t[2] == "ERR") a.ok = false;
  else return {std::nullopt, "ACK: status " + quote(t[2]) + " is not OK or ERR"};
  // The text is the rest of the line after the status token, single-spaced.
  for (std::size_t i = 3; i < t.size(); ++i) {
    if (!a.text.empty()) a.text += ' ';
    a.text += t[i];
  }
  return {ControllerLine{std::move(a)}, {}};
}

void append_real(std::string& out, double v) {
  char buf[32];
  // Shortest text that reads back to the same double.
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

void append_int(std::string& out, std::int64_t v) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

}  // namespace

const char* to_keyword(Motion m) {
  switch (m) {
    case Motion::kRunning: return "RUNNING";
    case Motion::kSlow: return "SLOW";
    case Motion::kPaused: return "PAUSED";
  }
  return "PAUSED";
}

const char* to_keyword(BridgeOp op) {
  switch (op) {
    case BridgeOp::kHeartbeat: return "HB";
    case BridgeOp::kStop: return "STOP";
    case BridgeOp::kSlow: return "SLOW";
    case BridgeOp::kResume: return "RESUME";
  }
  return "STOP";
}

std::vector<std::string_view> split_tokens(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && line[i] == ' ') ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ') ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

std::optional<std::int64_t> parse_integer(std::string_view t) {
  std::size_t i = (!t.empty() && t[0] == '-') ? 1 : 0;
  if (i == t.size()) return std::nullopt;
  for (std::size_t k = i; k < t.size(); ++k)
    if (!is_digit(t[k])) return std::nullopt;
  std::int64_t v = 0;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  if (r.ec != std::errc{} || r.ptr != t.data() + t.size()) return std::nullopt;  // overflow
  return v;
}

std::optional<double> parse_real(std::string_view t) {
  // -?digits[.digits*] | -?.digits, then optional [eE][+-]?digits.
  std::size_t i = 0;
  if (i < t.size() && t[i] == '-') ++i;
  std::size_t mantissa_digits = 0;
  while (i < t.size() && is_digit(t[i])) ++i, ++mantissa_digits;
  if (i < t.size() && t[i] == '.') {
    ++i;
    while (i < t.size() && is_digit(t[i])) ++i, ++mantissa_digits;
  }
  if (mantissa_digits == 0) return std::nullopt;
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
    std::size_t exp_digits = 0;
    while (i < t.size() && is_digit(t[i])) ++i, ++exp_digits;
    if (exp_digits == 0) return std::nullopt;
  }
  if (i != t.size()) return std::nullopt;
  double v = 0.0;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  // result_out_of_range: overflow to inf, or underflow; both refused.
  if (r.ec != std::errc{} || r.ptr != t.data() + t.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

Parsed<ControllerLine> parse_controller_line(std::string_view line) {
  if (auto e = check_line(line); !e.empty()) return {std::nullopt, e};
  const auto tokens = split_tokens(line);
  const std::string_view kw = tokens.front();
  if (kw == "STATE") return parse_state(tokens);
  if (kw == "ACK") return parse_ack(tokens);
  if (kw == "HELLO") return parse_hello(tokens);
  return {std::nullopt, "unknown keyword " + quote(kw)};
}

Parsed<BridgeLine> parse_bridge_line(std::string_view line) {
  if (auto e = check_line(line); !e.empty()) return {std::nullopt, e};
  const auto tokens = split_tokens(line);
  const std::string_view kw = tokens.front();
  BridgeLine b;
  std::size_t expected = 2;
  if (kw == "HB") b.op = BridgeOp::kHeartbeat;
  else if (kw == "STOP") b.op = BridgeOp::kStop;
  else if (kw == "RESUME") b.op = BridgeOp::kResume;
  else if (kw == "SLOW") b.op = BridgeOp::kSlow, expected = 3;
  else return {std::nullopt, "unknown keyword " + quote(kw)};
  if (tokens.size() != expected)
    return {std::nullopt, count_error(kw, tokens.size(), std::to_string(expected))};
  Fields f(tokens);
  b.seq = f.integer("seq", std::numeric_limits<std::int64_t>::min(), std::numeric_limits<std::int64_t>::max());
  if (b.op == BridgeOp::kSlow) {
    b.limit_m_s = f.real("limit");
    if (f.ok() && !(b.limit_m_s > 0.0)) f.fail("limit", tokens[2], "must be > 0");
  }
  if (!f.ok()) return {std::nullopt, std::string(kw) + ": " + f.error()};
  return {b, {}};
}

std::string format(const BridgeLine& line) {
  std::string out = to_keyword(line.op);
  out += ' ';
  append_int(out, line.seq);
  if (line.op == BridgeOp::kSlow) {
    out += ' ';
    append_real(out, line.limit_m_s);
  }
  out += '\n';
  return out;
}

std::string format(const Hello& hello) {
  std::string out = "HELLO ";
  append_int(out, hello.version);
  out += ' ';
  out += hello.robot_name;
  out += ' ';
  append_int(out, hello.njoints);
  out += '\n';
  return out;
}

std::string format(const State& s) {
  std::string out = "STATE ";
  out.reserve(32 * (17 + s.joints.size()));
  append_int(out, s.seq);
  for (double v : {s.time_s, s.tcp_xyz_m[0], s.tcp_xyz_m[1], s.tcp_xyz_m[2], s.tcp_rpy_rad[0],
                   s.tcp_rpy_rad[1], s.tcp_rpy_rad[2]}) {
    out += ' ';
    append_real(out, v);
  }
  out += ' ';
  append_int(out, static_cast<std::int64_t>(s.joints.size()));
  for (double q : s.joints) {
    out += ' ';
    append_real(out, q);
  }
  for (std::int64_t v : {std::int64_t{s.shoulder}, std::int64_t{s.elbow}, std::int64_t{s.wrist}, std::int64_t{s.turns}}) {
    out += ' ';
    append_int(out, v);
  }
  out += ' ';
  append_real(out, s.speed_m_s);
  out += ' ';
  append_real(out, s.override);
  out += ' ';
  out += to_keyword(s.motion);
  out += '\n';
  return out;
}

std::string format(const Ack& ack) {
  std::string out = "ACK ";
  append_int(out, ack.seq);
  out += ack.ok ? " OK" : " ERR";
  if (!ack.text.empty()) {
    out += ' ';
    out += ack.text;
  }
  out += '\n';
  return out;
}

}  // namespace ssm::core::devices::robot_line
