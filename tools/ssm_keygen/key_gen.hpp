#pragma once
// Writing a new key file: 32 bytes from libsodium's randombytes_buf as 64
// lower-case hex digits and a newline, in a file created owner-only (0600).
// The file is created with O_CREAT|O_EXCL and mode 0600, so it is never
// readable by anyone else, not even for an instant, and an existing key is
// never overwritten by accident (losing a cell's key locks its processes out).
#include <filesystem>
#include <optional>
#include <string>

#include "ssm/core/base/message_auth.hpp"

namespace ssm::keygen {

// 32 random bytes (libsodium's CSPRNG).
core::AuthKey random_key();

// Writes `key` to `file`. Refuses an existing file unless `force`, in which
// case it is replaced atomically (written to a new 0600 file beside it, then
// renamed over it). On failure returns the error text, naming the file.
std::optional<std::string> write_key_file(const std::filesystem::path& file, const core::AuthKey& key, bool force);

}  // namespace ssm::keygen
