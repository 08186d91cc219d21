#pragma once
// ssm_logtool verify: which recorded messages carry a valid authentication
// tag (docs/authentication.md). The signed types (laser_scan_t, track_list_t,
// occlusion_map_t, robot_state_t, robot_circles_t, ssm_command_t) end with
// the trailer `sender, sender_seq, sent_utime, auth_tag[32]`; the tag is the
// last 32 bytes of the encoding, checked on the bytes as recorded
// (core::check_encoding). A type is known by its LCM fingerprint; every
// other type (and an unknown fingerprint) has no trailer and is counted as
// "not signed type".
#include <cstdint>
#include <filesystem>
#include <ostream>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "ssm/logger/lcm_schema.hpp"
#include "ssm/core/base/message_auth.hpp"
#include "ssm/logger/log_reader.hpp"

namespace ssm::logger {

// True for the full LCM names of the six signed types ("ssm.laser_scan_t", ...).
bool is_signed_type(std::string_view full_name);

// Every key of `path`: a directory (each `*.key` file in it, sorted by name)
// or one key file. Each file goes through core::load_key_file, which refuses
// a file that group or others may read; each problem is appended to `errors`
// (naming the file). A directory without key files is an error too.
struct LoadedKeys {
  std::vector<core::AuthKey> keys;
  std::vector<std::filesystem::path> files;  // the ones loaded
};
LoadedKeys load_key_dir(const std::filesystem::path& path, std::vector<std::string>& errors);

struct ChannelAuthCounts {
  std::string channel;
  uint64_t messages = 0;
  uint64_t valid = 0;            // signed type, tag valid under one of the keys
  uint64_t unsigned_count = 0;   // signed type, all-zero tag
  uint64_t invalid = 0;          // signed type, a tag no key gives (forged, altered, other key, cut short)
  uint64_t not_signed_type = 0;  // a type without the trailer, or an unknown payload
};

struct VerifyReport {
  std::vector<ChannelAuthCounts> channels;  // sorted by name
  ChannelAuthCounts total;                  // channel "total"
};

VerifyReport verify_log(const LogReader& reader, const logger::lcm_schema::Registry& types,
                        std::span<const core::AuthKey> keys);

// A table, one row per channel and a total row.
void print_verify(std::ostream& out, const VerifyReport& report);
// {"log":"...","keys":N,"channels":[{"channel":"SCAN_A","messages":..,"valid":..,"unsigned":..,
//  "invalid":..,"not_signed_type":..},...],"total":{...}}, indented (docs/json.md), and a newline.
void print_verify_json(std::ostream& out, const VerifyReport& report, std::string_view log, std::size_t keys);

}  // namespace ssm::logger
