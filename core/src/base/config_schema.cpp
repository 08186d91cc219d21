#include "ssm/core/base/config_schema.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace ssm::config {

std::string Range::problem(double v) const {
  if (admits(v)) return {};
  if (!std::isfinite(v)) return "must be finite";
  switch (kind) {
    case Kind::kAny: break;
    case Kind::kPositive: return "must be > 0, got " + std::to_string(v);
    case Kind::kNonNegative: return "must be >= 0, got " + std::to_string(v);
    case Kind::kClosed:
      return "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + std::to_string(v);
  }
  return {};
}

std::string Range::doc() const {
  switch (kind) {
    case Kind::kAny: return {};
    case Kind::kPositive: return "> 0";
    case Kind::kNonNegative: return ">= 0";
    case Kind::kClosed: return format_number(lo) + " .. " + format_number(hi);
  }
  return {};
}

std::string KeyPath::join(std::string_view leaf) const {
  std::string out(leaf);
  for (const KeyPath* p = this; p; p = p->parent)
    if (!p->key.empty()) out = std::string(p->key) + "." + out;
  return out;
}

bool TableInfo::knows(std::string_view key) const {
  for (const Row& row : rows_) {
    if (row.inline_keys ? row.section->knows(key) : row.key == key) return true;
  }
  return false;
}

void TableInfo::reject_unknown(const Reader& r) const {
  if (!r.valid()) return;
  for (const auto& kv : r.node()) {
    const std::string k = kv.first.as<std::string>("");
    if (!knows(k)) r.problem(k, "unknown key");
  }
}

namespace {

// A markdown table cell: a '|' would end it.
std::string cell(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

}  // namespace

std::string TableInfo::markdown() const {
  std::string out = "| key | type | required or default | range | meaning |\n|---|---|---|---|---|\n";
  markdown_rows(out, "");
  return out;
}

void TableInfo::markdown_rows(std::string& out, const std::string& prefix) const {
  for (const Row& row : rows_) {
    if (row.inline_keys) {
      row.section->markdown_rows(out, prefix);
      continue;
    }
    out += "| `" + prefix + row.key + "` | " + cell(row.type) + " | " + cell(row.need) + " | " + cell(row.range) +
           " | " + cell(row.doc) + " |\n";
    if (row.section) row.section->markdown_rows(out, prefix + row.key + ".");
  }
}

std::string format_number(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string TableInfo::format_default(double v) { return "`" + format_number(v) + "`"; }

std::string TableInfo::element_key(const std::string& key, std::size_t i) {
  return key + "[" + std::to_string(i) + "]";
}

std::size_t TableInfo::index_of(std::string_view key) const {
  for (std::size_t i = 0; i < rows_.size(); ++i)
    if (!rows_[i].inline_keys && rows_[i].key == key) return i;
  throw std::logic_error("config table: no key '" + std::string(key) + "'");
}

std::pair<std::size_t, std::size_t> TableInfo::pair_rows(const std::string& a, const std::string& b) {
  const std::size_t ia = index_of(a), ib = index_of(b);
  rows_[ia].need = rows_[ib].need = "exactly one of `" + a + "`, `" + b + "`";
  return {ia, ib};
}

std::string TableInfo::one_of_problem(std::size_t a, std::size_t b) const {
  return "give exactly one of " + rows_[a].key + " or " + rows_[b].key;
}

}  // namespace ssm::config
