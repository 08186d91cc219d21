#include "ssm/common/auth_config.hpp"

#include <stdexcept>

#include "ssm/core/base/key_file.hpp"

namespace ssm::common {

namespace {

std::string required_text(const config::Reader& r, const char* key) {
  std::string v = r.text(key);
  if (r.has(key) && v.empty()) r.problem(key, "must not be empty");
  return v;
}

}  // namespace

SigningConfig read_signing(const config::Reader& r, const std::filesystem::path& config_file) {
  SigningConfig s;
  if (!r.valid()) return s;
  r.reject_unknown({"sender", "key_file"});
  s.sender = required_text(r, "sender");
  const std::string file = required_text(r, "key_file");
  if (!file.empty()) {
    s.key_file = config::resolve_path(config_file, file);
    std::string error;
    if (const auto key = core::load_key_file(s.key_file, error))
      s.key = *key;
    else
      r.problem("key_file", error);
  }
  return s;
}

InputAuth read_input_auth(const config::Reader& r, const std::filesystem::path& config_file) {
  InputAuth a;
  if (!r.valid()) return a;
  r.reject_unknown({"sender", "key_files"});
  a.sender = required_text(r, "sender");
  a.keys = read_key_files(r, config_file);
  return a;
}

std::vector<core::AuthKey> read_key_files(const config::Reader& r, const std::filesystem::path& config_file) {
  std::vector<core::AuthKey> keys;
  const YAML::Node files = r.node()["key_files"];
  if (!files) {
    r.problem("key_files", "missing");
    return keys;
  }
  if (!files.IsSequence() || files.size() < 1 || files.size() > 2) {
    r.problem("key_files", "must list one key file, or two during a key changeover");
    return keys;
  }
  for (std::size_t i = 0; i < files.size(); ++i) {
    const std::string key = "key_files[" + std::to_string(i) + "]";
    const std::string name = files[i].IsScalar() ? files[i].as<std::string>() : std::string();
    if (name.empty()) {
      r.problem(key, "must be a file name");
      continue;
    }
    std::string error;
    if (const auto k = core::load_key_file(config::resolve_path(config_file, name), error))
      keys.push_back(*k);
    else
      r.problem(key, error);
  }
  return keys;
}

core::AuthKey load_key_or_throw(const std::filesystem::path& file) {
  std::string error;
  const auto key = core::load_key_file(file, error);
  if (!key) throw std::runtime_error(error);
  return *key;
}

}  // namespace ssm::common
