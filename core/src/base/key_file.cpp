#include "ssm/core/base/key_file.hpp"

#include <cctype>
#include <fstream>
#include <sstream>

namespace ssm::core::inline base {

namespace {

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

}  // namespace

std::optional<AuthKey> parse_key_hex(std::string_view text) {
  std::string digits;
  std::istringstream lines{std::string(text)};
  for (std::string line; std::getline(lines, line);) {
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    for (char ch : line)
      if (!std::isspace(static_cast<unsigned char>(ch))) digits.push_back(ch);
  }
  if (digits.size() != 2 * kAuthKeyBytes) return std::nullopt;
  AuthKey key{};
  for (std::size_t i = 0; i < key.size(); ++i) {
    const int hi = hex_value(digits[2 * i]), lo = hex_value(digits[2 * i + 1]);
    if (hi < 0 || lo < 0) return std::nullopt;
    key[i] = static_cast<std::uint8_t>(hi * 16 + lo);
  }
  return key;
}

std::string format_key_hex(const AuthKey& key) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string s;
  s.reserve(2 * key.size());
  for (auto b : key) {
    s.push_back(kDigits[b >> 4]);
    s.push_back(kDigits[b & 15]);
  }
  return s;
}

std::optional<std::string> key_permissions_problem(std::filesystem::perms p) {
  using std::filesystem::perms;
  constexpr perms kGroupOrOthers = perms::group_all | perms::others_all;
  if ((p & kGroupOrOthers) == perms::none) return std::nullopt;
  std::string who;
  if ((p & perms::group_all) != perms::none) who = "its group";
  if ((p & perms::others_all) != perms::none) who += who.empty() ? "others" : " and others";
  return "is accessible to " + who + " (chmod 600 it)";
}

std::optional<AuthKey> load_key_file(const std::filesystem::path& file, std::string& error) {
  std::error_code ec;
  const auto st = std::filesystem::status(file, ec);
  if (ec || !std::filesystem::is_regular_file(st)) {
    error = "key file '" + file.string() + "': not found or not a regular file";
    return std::nullopt;
  }
  if (auto problem = key_permissions_problem(st.permissions())) {
    error = "key file '" + file.string() + "' " + *problem;
    return std::nullopt;
  }
  std::ifstream in(file);
  if (!in) {
    error = "key file '" + file.string() + "': cannot be read";
    return std::nullopt;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  auto key = parse_key_hex(ss.str());
  if (!key) error = "key file '" + file.string() + "' must hold exactly 64 hexadecimal digits";
  return key;
}

std::vector<AuthKey> load_key_files(const std::vector<std::filesystem::path>& files,
                                    std::vector<std::string>& errors) {
  std::vector<AuthKey> keys;
  for (const auto& f : files) {
    std::string error;
    if (auto k = load_key_file(f, error))
      keys.push_back(*k);
    else
      errors.push_back(error);
  }
  return keys;
}

}  // namespace ssm::core::base
