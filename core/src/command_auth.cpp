#include "ssm/core/command_auth.hpp"

#include <sodium.h>

#include <bit>
#include <cstring>
#include <fstream>
#include <sstream>

namespace ssm::core {

namespace {

void put_u64(std::vector<std::uint8_t>& out, std::uint64_t v) {
  for (int shift = 56; shift >= 0; shift -= 8) out.push_back(static_cast<std::uint8_t>(v >> shift));
}
void put_string(std::vector<std::uint8_t>& out, const std::string& s) {
  put_u64(out, s.size());
  out.insert(out.end(), s.begin(), s.end());
}

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

}  // namespace

std::vector<std::uint8_t> canonical_bytes(const CommandFields& c) {
  static constexpr std::string_view kVersion = "ssm_command_t/1";
  std::vector<std::uint8_t> out(kVersion.begin(), kVersion.end());
  out.reserve(128 + c.sender.size() + c.reason.size() + c.robot_circle.size());
  put_u64(out, static_cast<std::uint64_t>(c.utime));
  put_u64(out, static_cast<std::uint64_t>(c.seq));
  put_string(out, c.sender);
  out.push_back(static_cast<std::uint8_t>(c.op));
  put_u64(out, std::bit_cast<std::uint64_t>(c.speed_limit_m_s));
  put_string(out, c.reason);
  put_u64(out, static_cast<std::uint64_t>(static_cast<std::int64_t>(c.object_id)));
  put_string(out, c.robot_circle);
  return out;
}

AuthTag sign_command(const CommandFields& c, const AuthKey& key) {
  const auto bytes = canonical_bytes(c);
  AuthTag tag{};
  crypto_auth_hmacsha256(tag.data(), bytes.data(), bytes.size(), key.data());
  return tag;
}

bool tag_matches(const CommandFields& c, const AuthTag& tag, const AuthKey& key) {
  const AuthTag expected = sign_command(c, key);
  return sodium_memcmp(expected.data(), tag.data(), tag.size()) == 0;
}

std::optional<AuthKey> parse_key_hex(std::string_view text) {
  std::string digits;
  std::istringstream lines{std::string(text)};
  for (std::string line; std::getline(lines, line);) {
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    for (char ch : line)
      if (!std::isspace(static_cast<unsigned char>(ch))) digits.push_back(ch);
  }
  if (digits.size() != 64) return std::nullopt;
  AuthKey key{};
  for (std::size_t i = 0; i < key.size(); ++i) {
    const int hi = hex_value(digits[2 * i]), lo = hex_value(digits[2 * i + 1]);
    if (hi < 0 || lo < 0) return std::nullopt;
    key[i] = static_cast<std::uint8_t>(hi * 16 + lo);
  }
  return key;
}

std::optional<AuthKey> load_key_file(const std::filesystem::path& file, std::string& error) {
  std::ifstream in(file);
  if (!in) {
    error = "cannot read key file '" + file.string() + "'";
    return std::nullopt;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  auto key = parse_key_hex(ss.str());
  if (!key) error = "key file '" + file.string() + "' must hold exactly 64 hexadecimal digits";
  return key;
}

const char* to_string(AuthVerdict v) {
  switch (v) {
    case AuthVerdict::kAccepted: return "accepted";
    case AuthVerdict::kUnsigned: return "unsigned";
    case AuthVerdict::kBadTag: return "bad tag";
    case AuthVerdict::kStale: return "stale";
    case AuthVerdict::kFromFuture: return "from the future";
    case AuthVerdict::kReplayed: return "replayed";
  }
  return "?";
}

AuthVerdict CommandAuthenticator::check(const CommandFields& c, const std::optional<AuthTag>& tag,
                                        TimeUs now_us) {
  if (!tag) return AuthVerdict::kUnsigned;
  if (!tag_matches(c, *tag, key_)) return AuthVerdict::kBadTag;
  if (c.utime < now_us - window_.max_age_us) return AuthVerdict::kStale;
  if (c.utime > now_us + window_.max_skew_us) return AuthVerdict::kFromFuture;
  const auto it = last_seq_.find(c.sender);
  if (it != last_seq_.end() && c.seq <= it->second) return AuthVerdict::kReplayed;
  last_seq_[c.sender] = c.seq;
  return AuthVerdict::kAccepted;
}

}  // namespace ssm::core
