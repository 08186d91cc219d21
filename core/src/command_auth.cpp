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
