#pragma once
// Event counts by name, as a sans-I/O session keeps them for its process's
// HEALTH message (which publishes each name with its total). A name never
// counted reads 0; iteration is in name order, so HEALTH lists are stable.
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <string_view>

namespace ssm::core::inline base {

class NamedCounters {
 public:
  using Map = std::map<std::string, std::uint64_t, std::less<>>;

  std::uint64_t get(std::string_view name) const {
    const auto it = counts_.find(name);
    return it == counts_.end() ? 0 : it->second;
  }
  void add(std::string_view name, std::uint64_t n = 1) {
    auto it = counts_.find(name);
    if (it == counts_.end()) it = counts_.emplace(std::string(name), 0).first;
    it->second += n;
  }
  Map::const_iterator begin() const { return counts_.begin(); }
  Map::const_iterator end() const { return counts_.end(); }
  std::size_t size() const { return counts_.size(); }

 private:
  Map counts_;
};

}  // namespace ssm::core::base
