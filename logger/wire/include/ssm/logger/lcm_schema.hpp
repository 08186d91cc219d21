#pragma once
// LCM type definitions (.lcm files) as data: a small parser and a registry
// that computes each struct's fingerprint exactly as lcm-gen does, so that a
// log can be decoded generically, for any type, by the fingerprint that
// starts every LCM payload. Pure: text in, values out.
#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace ssm::logger::lcm_schema {

enum class Primitive { kInt8, kInt16, kInt32, kInt64, kByte, kFloat, kDouble, kString, kBoolean };

// The primitive a type name denotes ("int32_t", "byte", ...), if any.
std::optional<Primitive> primitive_from_name(std::string_view name);

struct Dimension {
  bool variable = false;  // sized by an earlier integer member of the same struct
  std::string size;       // that member's name, or the constant's text ("4")
  int64_t fixed = 0;      // the constant, when !variable
};

struct Member {
  std::string name;
  std::string type;                    // primitive name, or the full struct name "pkg.name"
  std::optional<Primitive> primitive;  // empty for nested structs
  std::vector<Dimension> dims;         // empty for a scalar
};

struct Struct {
  std::string package;  // may be empty
  std::string name;
  std::vector<Member> members;
  std::string full_name() const { return package.empty() ? name : package + "." + name; }
};

// A problem in .lcm text, with the source name and line.
class ParseError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Parses the structs of one .lcm file (constants are accepted and skipped;
// enums, which LCM deprecates, are rejected). Struct member types without a
// package get the file's package. Throws ParseError.
std::vector<Struct> parse(std::string_view text, std::string_view source_name);

// lcm-gen's per-struct hash (member names, primitive type names and
// dimensions; nested types contribute later, through fingerprint()).
int64_t base_hash(const Struct& s);

// Every known struct, looked up by name or by fingerprint.
class Registry {
 public:
  // Adds the structs of one .lcm file. Throws ParseError (also for a
  // duplicate struct name).
  void add_text(std::string_view text, std::string_view source_name);
  void add(Struct s);

  // Checks that every nested type and every variable dimension resolves and
  // computes fingerprints. Throws ParseError naming the first problem.
  void finalize();

  const Struct* find(std::string_view full_name) const;
  // The struct whose fingerprint this is; nullptr when unknown or when two
  // known structs share it (then it cannot be decoded without guessing).
  const Struct* find_by_fingerprint(uint64_t fingerprint) const;
  // The fingerprint lcm-gen's getHash() returns. Requires finalize().
  uint64_t fingerprint(std::string_view full_name) const;
  std::vector<std::string> names() const;
  std::size_t size() const { return structs_.size(); }

 private:
  uint64_t compute_hash(const Struct& s, std::vector<const Struct*>& parents) const;

  std::map<std::string, Struct, std::less<>> structs_;
  std::map<std::string, uint64_t, std::less<>> fingerprints_;
  std::multimap<uint64_t, const Struct*> by_fingerprint_;
};

}  // namespace ssm::logger::lcm_schema
