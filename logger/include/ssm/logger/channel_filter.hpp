#pragma once
// Channel selection and renaming shared by the logger, replay and log tools.
// Regexes are ECMAScript (std::regex) and must match the WHOLE channel name,
// like LCM's own subscriptions: "SCAN_.*" selects SCAN_A, "SCAN" does not.
#include <map>
#include <regex>
#include <string>
#include <string_view>
#include <vector>

namespace ssm::logger {

class ChannelFilter {
 public:
  // Empty include = every channel; empty exclude = none. Throws
  // std::invalid_argument naming the bad regex.
  explicit ChannelFilter(const std::string& include = "", const std::string& exclude = "");
  bool accepts(std::string_view channel) const;  // decisions are cached per channel

 private:
  bool has_include_ = false, has_exclude_ = false;
  std::regex include_, exclude_;
  mutable std::map<std::string, bool, std::less<>> cache_;
};

// --remap FROM=TO (repeatable): exact channel names; a channel not listed
// keeps its name.
class ChannelRemap {
 public:
  ChannelRemap() = default;
  // Parses "FROM=TO" items; throws std::invalid_argument on a malformed
  // item or a FROM given twice.
  explicit ChannelRemap(const std::vector<std::string>& items);
  const std::string& apply(const std::string& channel) const;
  std::size_t size() const { return map_.size(); }

 private:
  std::map<std::string, std::string, std::less<>> map_;
};

}  // namespace ssm::logger
