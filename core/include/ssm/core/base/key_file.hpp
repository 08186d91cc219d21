#pragma once
// Key files (docs/authentication.md): one line of 64 hexadecimal digits (32
// random bytes), `#` comments allowed, written by `ssm_keygen FILE`. A key
// file that group or others may read is refused: the key is the only thing
// that tells the cell's own processes from anyone else on the network.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ssm/core/base/message_auth.hpp"

namespace ssm::core::inline base {

// Parses 64 hex digits (whitespace and `#` comments ignored).
std::optional<AuthKey> parse_key_hex(std::string_view text);
// 64 lower-case hex digits.
std::string format_key_hex(const AuthKey& key);

// What is wrong with a key file's permissions, or nothing: any group or other
// permission bit is refused (chmod 600 fixes it).
std::optional<std::string> key_permissions_problem(std::filesystem::perms p);

// Reads a key file: exists, owner-only permissions, 64 hex digits. On failure
// `error` names the file and says what is wrong and how to fix it.
std::optional<AuthKey> load_key_file(const std::filesystem::path& file, std::string& error);

// Loads one or two key files (two during a key changeover: the old and the new
// key are both accepted). Errors are appended to `errors`, one per file.
std::vector<AuthKey> load_key_files(const std::vector<std::filesystem::path>& files,
                                    std::vector<std::string>& errors);

}  // namespace ssm::core::base
