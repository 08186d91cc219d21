#pragma once
// Authentication of robot commands (SPEC section 13): anyone may stop the
// robot, only the configured monitor may let it move. The monitor signs each
// command with HMAC-SHA256 over a canonical encoding of its fields, using a
// key shared with the bridge; the bridge checks the tag, the time window and
// that the sequence number increases (no replays).
//
// Key file: one line of 64 hexadecimal digits (32 bytes); `#` comments allowed.
// Generate one with: head -c 32 /dev/urandom | xxd -p -c 64 > cell.key
#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ssm/core/key_file.hpp"
#include "ssm/core/message_auth.hpp"
#include "ssm/core/time.hpp"

namespace ssm::core {


// ssm_command_t.OP_* values.
enum class CommandOp : std::int8_t { kResume = 0, kSlow = 1, kStop = 2 };

// The signed fields of an ssm_command_t.
struct CommandFields {
  TimeUs utime = 0;
  std::int64_t seq = 0;
  std::string sender;
  CommandOp op = CommandOp::kStop;
  double speed_limit_m_s = 0.0;
  std::string reason;
  std::int32_t object_id = -1;
  std::string robot_circle;
};

// Fixed-order, length-prefixed, big-endian encoding; a version tag in front.
std::vector<std::uint8_t> canonical_bytes(const CommandFields& c);

AuthTag sign_command(const CommandFields& c, const AuthKey& key);
// Constant-time comparison.
bool tag_matches(const CommandFields& c, const AuthTag& tag, const AuthKey& key);


enum class AuthVerdict {
  kAccepted,
  kUnsigned,     // no tag
  kBadTag,       // tag does not match: wrong key or altered message
  kStale,        // older than the window
  kFromFuture,   // newer than now + allowed clock skew
  kReplayed,     // seq not above the last accepted one from that sender
};
const char* to_string(AuthVerdict v);

struct AuthWindow {
  DurationUs max_age_us = 500'000;   // a command older than this is refused
  DurationUs max_skew_us = 200'000;  // tolerated clock difference between hosts
};

// Stateful check of incoming commands (per sender: the last accepted seq).
class CommandAuthenticator {
 public:
  CommandAuthenticator(AuthKey key, AuthWindow window) : key_(key), window_(window) {}
  // `tag` empty when the message carried none. Accepting records seq.
  AuthVerdict check(const CommandFields& c, const std::optional<AuthTag>& tag, TimeUs now_us);

 private:
  AuthKey key_;
  AuthWindow window_;
  std::map<std::string, std::int64_t> last_seq_;
};

}  // namespace ssm::core
