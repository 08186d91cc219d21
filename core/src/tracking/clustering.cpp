#include "ssm/core/tracking/clustering.hpp"

#include <stdexcept>

namespace ssm::core::inline tracking {

void ClustererRegistry::add(std::string name, Factory factory) {
  for (auto& [n, f] : entries_)
    if (n == name) {
      f = std::move(factory);
      return;
    }
  entries_.emplace_back(std::move(name), std::move(factory));
}

bool ClustererRegistry::has(const std::string& name) const {
  for (const auto& e : entries_)
    if (e.first == name) return true;
  return false;
}

std::unique_ptr<Clusterer> ClustererRegistry::create(const std::string& name,
                                                     const ClusterParams& params) const {
  for (const auto& [n, f] : entries_)
    if (n == name) return f(params);
  std::string known;
  for (const auto& e : entries_) known += (known.empty() ? "" : ", ") + e.first;
  throw std::invalid_argument("unknown tracker implementation '" + name + "' (known: " + known + ")");
}

std::vector<std::string> ClustererRegistry::names() const {
  std::vector<std::string> out;
  for (const auto& e : entries_) out.push_back(e.first);
  return out;
}

}  // namespace ssm::core::tracking
