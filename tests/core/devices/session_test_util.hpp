#pragma once
// Shared by the session tests: the actions of one kind, in order.
#include <variant>
#include <vector>

namespace ssm::test {

template <typename T, typename... Kinds>
std::vector<T> actions_of(const std::vector<std::variant<Kinds...>>& actions) {
  std::vector<T> out;
  for (const auto& a : actions)
    if (const T* t = std::get_if<T>(&a)) out.push_back(*t);
  return out;
}

}  // namespace ssm::test
