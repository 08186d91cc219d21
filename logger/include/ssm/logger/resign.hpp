#pragma once
// ssm_replay --resign KEYFILE (bench work): recorded safety messages carry
// old tags, old sender_seqs and old utimes, so a live cell rejects them (as
// it must: that is a replay attack). Re-signing makes them fresh: each
// message of a signed type is decoded with its generated C++ type (chosen by
// fingerprint), gets a new sender_seq (per sender, counting up from the
// replay's start-up time in us, as a restarted sender does), sent_utime =
// now, and its epoch stamps moved by the replay's time map (the same mapping
// that paces the events, so a stamp is "now" when its message goes out);
// then it is re-encoded and signed (common::encode_signed). Sender names stay
// as recorded. Other types, and payloads that do not decode, are left as
// they are.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "ssm/core/base/message_auth.hpp"
#include "ssm/core/base/time.hpp"

namespace ssm::logger {

// Log time -> replay time: to_utime + (t - from_utime) / speed; speed 0 (as
// fast as possible) shifts only.
struct ReplayTimeMap {
  core::TimeUs from_utime = 0;  // log time of the pass's first event
  core::TimeUs to_utime = 0;    // wall time it is played at
  double speed = 1.0;
  core::TimeUs apply(core::TimeUs t) const;
};

class Resigner {
 public:
  enum class Result : uint8_t {
    kResigned,     // bytes() holds the new message
    kNotSigned,    // not a signed type: publish the recorded bytes
    kDecodeError,  // a signed type's fingerprint, but it does not decode: publish the recorded bytes
  };

  // `first_seq`: the replay's start-up time in us (each sender's first new
  // seq is first_seq + 1).
  Resigner(core::AuthKey key, int64_t first_seq) : key_(key), first_seq_(first_seq) {}

  Result resign(const uint8_t* data, std::size_t size, const ReplayTimeMap& map, core::TimeUs now_utime);
  const std::vector<uint8_t>& bytes() const { return buf_; }
  // The last seq given to `sender`, or first_seq when none yet.
  int64_t last_seq(const std::string& sender) const;

 private:
  template <typename Msg>
  Result redo(const uint8_t* data, std::size_t size, const ReplayTimeMap& map, core::TimeUs now_utime);

  core::MacKey key_;  // prepared once for every message
  int64_t first_seq_;
  std::map<std::string, int64_t, std::less<>> seq_;
  std::vector<uint8_t> buf_;
};

}  // namespace ssm::logger
