#include "ssm/core/base/config.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace ssm::config {

std::string Errors::to_string(std::string_view source) const {
  std::ostringstream out;
  for (const auto& p : problems_) {
    if (!source.empty()) out << source << ": ";
    out << (p.key.empty() ? "<root>" : p.key) << ": " << p.what << '\n';
  }
  return out.str();
}

ConfigError::ConfigError(std::string source, Errors errors)
    : std::runtime_error("invalid configuration " + source + " (" + std::to_string(errors.size()) +
                         " problem" + (errors.size() == 1 ? "" : "s") + "):\n" +
                         errors.to_string(source)),
      errors_(std::move(errors)) {}

Reader::Reader(YAML::Node node, std::string path, Errors& errors)
    : node_(std::move(node)), path_(std::move(path)), errors_(&errors) {}

std::string Reader::key_path(std::string_view key) const {
  if (path_.empty()) return std::string(key);
  if (!key.empty() && key.front() == '[') return path_ + std::string(key);
  return path_ + "." + std::string(key);
}

YAML::Node Reader::get(std::string_view key) const {
  if (!node_.IsMap()) return YAML::Node();
  // yaml-cpp's operator[] on a const node does not insert.
  const YAML::Node& n = node_;
  YAML::Node v = n[std::string(key)];
  // A missing key yields an "invalid" node whose type queries throw; hand out
  // a valid Undefined node instead so callers can ask IsMap() and the like.
  if (!v.IsDefined()) return YAML::Node(YAML::NodeType::Undefined);
  return v;
}

bool Reader::has(std::string_view key) const {
  const YAML::Node n = get(key);
  return n.IsDefined() && !n.IsNull();
}

void Reader::problem(std::string_view key, std::string what) const {
  errors_->add(key_path(key), std::move(what));
}

namespace {
template <class T>
bool convert(const YAML::Node& n, T& out) {
  if (!n.IsScalar()) return false;
  try {
    out = n.as<T>();
    return true;
  } catch (const YAML::Exception&) {
    return false;
  }
}
}  // namespace

double Reader::number(std::string_view key) const {
  if (!has(key)) {
    problem(key, "missing (required number)");
    return NAN;
  }
  double v = NAN;
  if (!convert(get(key), v)) {
    problem(key, "must be a number");
    return NAN;
  }
  if (!std::isfinite(v)) problem(key, "must be finite");
  return v;
}

long long Reader::integer(std::string_view key) const {
  if (!has(key)) {
    problem(key, "missing (required integer)");
    return 0;
  }
  long long v = 0;
  if (!convert(get(key), v)) problem(key, "must be an integer");
  return v;
}

std::string Reader::text(std::string_view key) const {
  if (!has(key)) {
    problem(key, "missing (required string)");
    return {};
  }
  const YAML::Node n = get(key);
  if (!n.IsScalar()) {
    problem(key, "must be a string");
    return {};
  }
  return n.Scalar();
}

bool Reader::flag(std::string_view key) const {
  if (!has(key)) {
    problem(key, "missing (required true/false)");
    return false;
  }
  bool v = false;
  if (!convert(get(key), v)) problem(key, "must be true or false");
  return v;
}

std::vector<double> Reader::numbers(std::string_view key) const {
  std::vector<double> out;
  if (!has(key)) {
    problem(key, "missing (required list of numbers)");
    return out;
  }
  const YAML::Node n = get(key);
  if (!n.IsSequence()) {
    problem(key, "must be a list of numbers");
    return out;
  }
  for (std::size_t i = 0; i < n.size(); ++i) {
    double v = NAN;
    if (!convert(n[i], v) || !std::isfinite(v))
      problem(std::string(key) + "[" + std::to_string(i) + "]", "must be a finite number");
    out.push_back(v);
  }
  return out;
}

double Reader::number_or(std::string_view key, double fallback) const {
  return has(key) ? number(key) : fallback;
}
long long Reader::integer_or(std::string_view key, long long fallback) const {
  return has(key) ? integer(key) : fallback;
}
std::string Reader::text_or(std::string_view key, std::string fallback) const {
  return has(key) ? text(key) : fallback;
}
bool Reader::flag_or(std::string_view key, bool fallback) const {
  return has(key) ? flag(key) : fallback;
}

Reader Reader::child(std::string_view key) const {
  const YAML::Node n = get(key);
  if (!n.IsDefined() || n.IsNull()) {
    problem(key, "missing (required section)");
  } else if (!n.IsMap()) {
    problem(key, "must be a mapping");
  }
  if (n.IsMap()) return Reader(n, key_path(key), *errors_);
  return Reader(YAML::Node(), key_path(key), *errors_);
}

std::vector<Reader> Reader::list(std::string_view key) const {
  if (!has(key)) {
    problem(key, "missing (required list)");
    return {};
  }
  return list_or_empty(key);
}

std::vector<Reader> Reader::list_or_empty(std::string_view key) const {
  std::vector<Reader> out;
  const YAML::Node n = get(key);
  if (!n.IsDefined() || n.IsNull()) return out;
  if (!n.IsSequence()) {
    problem(key, "must be a list");
    return out;
  }
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string p = key_path(key) + "[" + std::to_string(i) + "]";
    if (!n[i].IsMap()) errors_->add(p, "must be a mapping");
    if (n[i].IsMap())
      out.emplace_back(n[i], p, *errors_);
    else
      out.emplace_back(YAML::Node(), p, *errors_);
  }
  return out;
}

void Reader::require_positive(std::string_view key, double value) const {
  if (std::isfinite(value) && !(value > 0.0))
    problem(key, "must be > 0, got " + std::to_string(value));
}
void Reader::require_non_negative(std::string_view key, double value) const {
  if (std::isfinite(value) && value < 0.0)
    problem(key, "must be >= 0, got " + std::to_string(value));
}
void Reader::require_range(std::string_view key, double value, double lo, double hi) const {
  if (std::isfinite(value) && (value < lo || value > hi))
    problem(key, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                     std::to_string(value));
}
void Reader::require_one_of(std::string_view key, const std::string& value,
                            std::initializer_list<std::string_view> allowed) const {
  if (std::find(allowed.begin(), allowed.end(), value) != allowed.end()) return;
  std::string list;
  for (auto a : allowed) list += (list.empty() ? "" : "|") + std::string(a);
  problem(key, "must be one of " + list + ", got '" + value + "'");
}

void Reader::reject_unknown(std::initializer_list<std::string_view> known) const {
  if (!node_.IsMap()) return;
  for (const auto& kv : node_) {
    const std::string k = kv.first.as<std::string>("");
    if (std::find(known.begin(), known.end(), k) == known.end()) problem(k, "unknown key");
  }
}

std::optional<YAML::Node> load_yaml_file(const std::filesystem::path& file, Errors& errors) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    errors.add("", "cannot read file '" + file.string() + "'");
    return std::nullopt;
  }
  try {
    return YAML::LoadFile(file.string());
  } catch (const YAML::ParserException& e) {
    errors.add("", "YAML syntax error at line " + std::to_string(e.mark.line + 1) + ", column " +
                       std::to_string(e.mark.column + 1) + ": " + e.msg);
  } catch (const YAML::Exception& e) {
    errors.add("", std::string("cannot load YAML: ") + e.what());
  }
  return std::nullopt;
}

std::filesystem::path resolve_path(const std::filesystem::path& referring_file,
                                   const std::string& value) {
  const std::filesystem::path p(value);
  if (p.is_absolute()) return p;
  std::error_code ec;
  const auto beside = referring_file.parent_path() / p;
  if (std::filesystem::exists(beside, ec)) return beside.lexically_normal();
  return p;
}

}  // namespace ssm::config
