#pragma once
// The authentication parts of a process's YAML config (docs/authentication.md):
//
//   signing: {sender: tracker, key_file: ../keys/demo_cell.key}        # what this process publishes
//   tracks:  {sender: tracker, key_files: [../keys/demo_cell.key]}     # one accepted input
//
// `key_files` holds one file, or two during a key changeover (both accepted).
// Key files are resolved next to the config file, must be owner-only (chmod
// 600) and hold 64 hex digits; every problem is recorded by its key path.
#include <filesystem>
#include <string>
#include <vector>

#include "ssm/common/signed_channel.hpp"
#include "ssm/core/base/config.hpp"
#include "ssm/core/base/message_auth.hpp"

namespace ssm::common {

struct SigningConfig {
  std::string sender;
  std::filesystem::path key_file;
  core::AuthKey key{};
};

// Reads {sender, key_file} (both required).
SigningConfig read_signing(const config::Reader& r, const std::filesystem::path& config_file);

// Reads {sender, key_files: [1 or 2 files]} (both required) into an InputAuth
// whose windows and skew bound the caller sets.
InputAuth read_input_auth(const config::Reader& r, const std::filesystem::path& config_file);

// Reads `key_files: [1 or 2 files]` of `r` (required), each problem by its key.
std::vector<core::AuthKey> read_key_files(const config::Reader& r, const std::filesystem::path& config_file);

// For command-line programs: loads one key file or throws std::runtime_error naming it.
core::AuthKey load_key_or_throw(const std::filesystem::path& file);

}  // namespace ssm::common
