#include "ssm/logger/channel_filter.hpp"

#include <stdexcept>

namespace ssm::logger {

namespace {
std::regex compile(const std::string& re, const char* flag) {
  try {
    return std::regex(re, std::regex::ECMAScript | std::regex::optimize);
  } catch (const std::regex_error& e) {
    throw std::invalid_argument(std::string(flag) + " '" + re + "' is not a valid regex: " + e.what());
  }
}
}  // namespace

ChannelFilter::ChannelFilter(const std::string& include, const std::string& exclude)
    : has_include_(!include.empty()), has_exclude_(!exclude.empty()) {
  if (has_include_) include_ = compile(include, "--channels");
  if (has_exclude_) exclude_ = compile(exclude, "--exclude");
}

bool ChannelFilter::accepts(std::string_view channel) const {
  if (const auto it = cache_.find(channel); it != cache_.end()) return it->second;
  const std::string name(channel);
  const bool ok = (!has_include_ || std::regex_match(name, include_)) &&
                  !(has_exclude_ && std::regex_match(name, exclude_));
  cache_.emplace(name, ok);
  return ok;
}

ChannelRemap::ChannelRemap(const std::vector<std::string>& items) {
  for (const std::string& item : items) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == item.size() || item.find('=', eq + 1) != std::string::npos)
      throw std::invalid_argument("--remap '" + item + "': expected FROM=TO");
    const std::string from = item.substr(0, eq);
    if (!map_.emplace(from, item.substr(eq + 1)).second)
      throw std::invalid_argument("--remap: channel '" + from + "' remapped twice");
  }
}

const std::string& ChannelRemap::apply(const std::string& channel) const {
  const auto it = map_.find(channel);
  return it == map_.end() ? channel : it->second;
}

}  // namespace ssm::logger
