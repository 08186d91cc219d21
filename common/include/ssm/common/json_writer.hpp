#pragma once
// The project's JSON output conventions, on top of nlohmann::json
// (docs/json.md). Every JSON the project writes is built as a Json value and
// turned into text here, so every file follows the same rules:
//  - members stay in the order they were added (ordered_json);
//  - a number that is not finite (NaN, +-infinity) is written as null, and so
//    is an empty std::optional: "a value that is not a number is null";
//  - doubles in the shortest form that reads back to the same value,
//    integers (int64 stamps) exactly;
//  - text as UTF-8; a byte that is not valid UTF-8 becomes U+FFFD instead of
//    an exception (a log or a path may hold anything).
#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace ssm::common {

using Json = nlohmann::ordered_json;

// kCompact: one line, no spaces (JSON lines: ssm_logtool dump).
// kIndented: one member per line, two spaces per level (files and --json output people also read).
enum class JsonLayout { kCompact, kIndented };

// j as text, without a final newline.
std::string json_text(const Json& j, JsonLayout layout);

}  // namespace ssm::common

// An empty optional is null; one with a value is that value.
template <typename T>
struct nlohmann::adl_serializer<std::optional<T>> {
  template <typename BasicJson>
  static void to_json(BasicJson& j, const std::optional<T>& v) {
    if (v) j = *v; else j = nullptr;
  }
};
