#include "ssm/core/devices/sim_controller_protocol.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace ssm::core::inline devices::controller {

namespace {

std::vector<std::string_view> split(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && s[i] == ' ') ++i;
    const std::size_t b = i;
    while (i < s.size() && s[i] != ' ') ++i;
    if (i > b) out.push_back(s.substr(b, i - b));
  }
  return out;
}

std::optional<std::int64_t> to_int(std::string_view t) {
  if (t.empty()) return std::nullopt;
  const bool neg = t[0] == '-';
  const std::string_view digits = neg ? t.substr(1) : t;
  if (digits.empty()) return std::nullopt;
  for (const char c : digits)
    if (c < '0' || c > '9') return std::nullopt;
  std::int64_t v = 0;
  const auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || p != t.data() + t.size()) return std::nullopt;
  return v;
}

std::optional<double> to_real(std::string_view t) {
  // Plain or exponent notation only: digits, sign, '.', 'e'/'E' (no nan/inf/hex).
  if (t.empty()) return std::nullopt;
  for (const char c : t)
    if (!((c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.' || c == 'e' || c == 'E')) return std::nullopt;
  double v = 0;
  const auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || p != t.data() + t.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace

std::variant<BridgeLine, LineError> parse_bridge_line(std::string_view line) {
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  if (line.size() + 1 > kMaxLineBytes) return LineError{std::nullopt, "line too long"};
  const auto tok = split(line);
  if (tok.empty()) return LineError{std::nullopt, "empty line"};
  const std::string_view kw = tok[0];
  std::optional<std::int64_t> seq;
  if (tok.size() >= 2) seq = to_int(tok[1]);
  BridgeLine out;
  std::size_t expected = 2;
  if (kw == "HB") out.op = BridgeOp::kHeartbeat;
  else if (kw == "STOP") out.op = BridgeOp::kStop;
  else if (kw == "RESUME") out.op = BridgeOp::kResume;
  else if (kw == "SLOW") out.op = BridgeOp::kSlow, expected = 3;
  else return LineError{seq, "unknown keyword"};
  if (!seq) return LineError{std::nullopt, "bad seq"};
  if (tok.size() != expected) return LineError{seq, "wrong number of tokens"};
  out.seq = *seq;
  if (out.op == BridgeOp::kSlow) {
    const auto limit = to_real(tok[2]);
    if (!limit || *limit <= 0.0) return LineError{seq, "bad limit"};
    out.limit_m_s = *limit;
  }
  return out;
}

std::string format_hello(std::string_view robot_name, int njoints) {
  return "HELLO 1 " + std::string(robot_name) + " " + std::to_string(njoints) + "\n";
}

std::string format_state(const StateLine& s) {
  std::string out;
  out.reserve(256);
  char buf[64];
  auto num = [&](double v) {
    const int n = std::snprintf(buf, sizeof buf, " %.6f", v == 0.0 ? 0.0 : v);  // no "-0.000000"
    out.append(buf, static_cast<std::size_t>(n));
  };
  out += "STATE " + std::to_string(s.seq);
  num(s.time_s);
  for (const double v : {s.x, s.y, s.z, s.roll, s.pitch, s.yaw}) num(v);
  out += " " + std::to_string(s.joints.size());
  for (const double q : s.joints) num(q);
  for (const int f : {s.shoulder, s.elbow, s.wrist, s.turns}) out += " " + std::to_string(f);
  num(s.speed_m_s);
  num(s.override_value);
  out += " " + s.motion + "\n";
  return out;
}

std::string format_ack(std::int64_t seq, bool ok, std::string_view why) {
  std::string out = "ACK " + std::to_string(seq) + (ok ? " OK" : " ERR");
  if (!ok && !why.empty()) out += " " + std::string(why);
  return out + "\n";
}

void LineSplitter::feed(std::string_view bytes) {
  for (const char c : bytes) {
    if (c == '\n') {
      if (overflow_) ready_.emplace_back(std::string(), true);
      else ready_.emplace_back(std::move(current_), false);
      current_.clear();
      overflow_ = false;
      continue;
    }
    if (overflow_) continue;
    if (current_.size() + 1 >= kMaxLineBytes) {
      overflow_ = true;
      current_.clear();
      continue;
    }
    current_.push_back(c);
  }
}

std::optional<std::string> LineSplitter::next(bool& too_long) {
  if (pos_ >= ready_.size()) {
    ready_.clear();
    pos_ = 0;
    return std::nullopt;
  }
  too_long = ready_[pos_].second;
  return std::move(ready_[pos_++].first);
}

}  // namespace ssm::core::devices::controller
