#pragma once
// One enum <-> name table: the only place an enum's names are spelled. Config
// reading, to_string, command-line checks and the documented schema all take
// the names from it.
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ssm::core::inline base {

template <class E>
struct EnumName {
  E value;
  std::string_view name;
};

template <class E, std::size_t N>
struct EnumNames {
  std::array<EnumName<E>, N> entries;

  std::optional<E> parse(std::string_view s) const {
    for (const auto& e : entries)
      if (e.name == s) return e.value;
    return std::nullopt;
  }
  // "?" for a value outside the table. The names are string literals, so
  // name(e).data() is NUL-terminated.
  std::string_view name(E value) const {
    for (const auto& e : entries)
      if (e.value == value) return e.name;
    return "?";
  }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& e : entries) out.emplace_back(e.name);
    return out;
  }
  // "a|b|c" with sep "|"; each name wrapped in `quote` on both sides.
  std::string joined(std::string_view sep, std::string_view quote = {}) const {
    std::string out;
    for (const auto& e : entries) {
      if (!out.empty()) out += sep;
      out.append(quote).append(e.name).append(quote);
    }
    return out;
  }
};

}  // namespace ssm::core::base
