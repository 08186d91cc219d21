#pragma once
// YAML configuration with validation that collects every problem by its key
// path ("cell.scanners[1].yaw_deg: missing") instead of stopping at the first.
// Required keys have no defaults; optional ones say their default at the call.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <initializer_list>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace ssm::config {

struct Problem {
  std::string key;   // full key path, e.g. "robot.motion.speed_m_s"
  std::string what;  // e.g. "missing", "must be > 0, got -1"
};

class Errors {
 public:
  void add(std::string key, std::string what) { problems_.push_back({std::move(key), std::move(what)}); }
  bool empty() const { return problems_.empty(); }
  std::size_t size() const { return problems_.size(); }
  const std::vector<Problem>& problems() const { return problems_; }
  // One problem per line: "<source>: <key>: <what>".
  std::string to_string(std::string_view source = {}) const;

 private:
  std::vector<Problem> problems_;
};

// Thrown by loaders once every problem has been collected.
class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string source, Errors errors);
  const Errors& errors() const { return errors_; }

 private:
  Errors errors_;
};

// A view on one YAML mapping with its key path; every accessor that fails
// records a problem and returns a harmless value so that checking continues.
class Reader {
 public:
  Reader(YAML::Node node, std::string path, Errors& errors);

  const std::string& path() const { return path_; }
  const YAML::Node& node() const { return node_; }
  Errors& errors() const { return *errors_; }
  bool valid() const { return node_.IsMap(); }
  bool has(std::string_view key) const;
  std::string key_path(std::string_view key) const;

  // Required values: a problem when missing or of the wrong type.
  double number(std::string_view key) const;
  long long integer(std::string_view key) const;
  std::string text(std::string_view key) const;
  bool flag(std::string_view key) const;
  std::vector<double> numbers(std::string_view key) const;  // a sequence of numbers

  // Optional values with the default the caller states.
  double number_or(std::string_view key, double fallback) const;
  long long integer_or(std::string_view key, long long fallback) const;
  std::string text_or(std::string_view key, std::string fallback) const;
  bool flag_or(std::string_view key, bool fallback) const;

  // A required nested mapping; an invalid Reader (valid() false) when absent.
  Reader child(std::string_view key) const;
  // A required sequence of mappings.
  std::vector<Reader> list(std::string_view key) const;
  // An optional sequence of mappings (empty when absent).
  std::vector<Reader> list_or_empty(std::string_view key) const;

  // Range checks on values already read; they record the problem.
  void require_positive(std::string_view key, double value) const;
  void require_non_negative(std::string_view key, double value) const;
  void require_range(std::string_view key, double value, double lo, double hi) const;
  void require_one_of(std::string_view key, const std::string& value,
                      std::initializer_list<std::string_view> allowed) const;
  void problem(std::string_view key, std::string what) const;

  // Unknown keys are problems: a typo must not become a silent default.
  void reject_unknown(std::initializer_list<std::string_view> known) const;

 private:
  YAML::Node get(std::string_view key) const;
  YAML::Node node_;
  std::string path_;
  Errors* errors_;
};

// Parses a YAML file; a syntax error becomes a problem with line and column.
// Returns nothing when the file cannot be read or parsed.
std::optional<YAML::Node> load_yaml_file(const std::filesystem::path& file, Errors& errors);

// A relative path inside a config file is looked up next to that file first,
// then in the current directory (runs start from the project root).
std::filesystem::path resolve_path(const std::filesystem::path& referring_file,
                                   const std::string& value);

}  // namespace ssm::config
