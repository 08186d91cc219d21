#pragma once
// What a configuration table (config_table.hpp) says whatever struct it
// fills: the documented rows of a section, the keys it knows, the ranges of
// its numbers and the key paths of its problems.
#include <cmath>
#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "ssm/core/base/config.hpp"

namespace ssm::config {

// The admissible values of a number.
struct Range {
  enum class Kind { kAny, kPositive, kNonNegative, kClosed };
  Kind kind = Kind::kAny;
  double lo = 0.0, hi = 0.0;

  static Range any() { return {}; }
  static Range positive() { return {Kind::kPositive}; }
  static Range non_negative() { return {Kind::kNonNegative}; }
  static Range closed(double lo, double hi) { return {Kind::kClosed, lo, hi}; }

  // v is finite and in the range (inline: checks run on every decision).
  bool admits(double v) const {
    if (!std::isfinite(v)) return false;
    switch (kind) {
      case Kind::kAny: return true;
      case Kind::kPositive: return v > 0.0;
      case Kind::kNonNegative: return v >= 0.0;
      case Kind::kClosed: return v >= lo && v <= hi;
    }
    return false;
  }
  // What is wrong with v, in Reader's words ("must be > 0, got -1.000000",
  // "must be finite"), or "" when v is admissible.
  std::string problem(double v) const;
  std::string doc() const;  // "> 0", ">= 0", "10 .. 1000", "" for any
};

// Shortest round-trip form of a number ("0.01", "20"), for the schema.
std::string format_number(double v);

// A key path put together only when a problem is recorded: check() runs on
// every decision and must not allocate while everything is fine.
struct KeyPath {
  const KeyPath* parent = nullptr;
  std::string_view key;  // "" at the root
  std::string join(std::string_view leaf) const;  // "a.b.leaf"
};

// The accessor of a section whose keys fill the same struct as its parent's.
inline constexpr auto whole = [](auto& t) -> auto& { return t; };

// What a table documents and which keys it knows, whatever struct it fills.
class TableInfo {
 public:
  struct Row {
    std::string key, type, need, range, doc;  // need: "required", "optional" or the default
    std::shared_ptr<const TableInfo> section;  // the keys of a nested mapping
    bool inline_keys = false;                  // the section's keys stand in this mapping
  };
  const std::vector<Row>& rows() const { return rows_; }
  bool knows(std::string_view key) const;
  // An "unknown key" problem for every key of r's mapping the table does not know.
  void reject_unknown(const Reader& r) const;
  // | key | type | required or default | range | meaning |, nested keys as `a.b`.
  std::string markdown() const;

 protected:
  void markdown_rows(std::string& out, const std::string& prefix) const;
  static std::string format_default(double v);
  static std::string element_key(const std::string& key, std::size_t i);  // "key[i]"
  // The row of a key of this table (not of an inline section); throws std::logic_error.
  std::size_t index_of(std::string_view key) const;
  // Marks two keys as alternatives in the schema; their rows.
  std::pair<std::size_t, std::size_t> pair_rows(const std::string& a, const std::string& b);
  std::string one_of_problem(std::size_t a, std::size_t b) const;  // "give exactly one of a or b"
  std::vector<Row> rows_;
};

}  // namespace ssm::config
