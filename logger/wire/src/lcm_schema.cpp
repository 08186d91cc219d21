#include "ssm/logger/lcm_schema.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>

namespace ssm::logger::lcm_schema {

std::optional<Primitive> primitive_from_name(std::string_view name) {
  static constexpr std::pair<std::string_view, Primitive> kNames[] = {
      {"int8_t", Primitive::kInt8},     {"int16_t", Primitive::kInt16},
      {"int32_t", Primitive::kInt32},   {"int64_t", Primitive::kInt64},
      {"byte", Primitive::kByte},       {"float", Primitive::kFloat},
      {"double", Primitive::kDouble},   {"string", Primitive::kString},
      {"boolean", Primitive::kBoolean}};
  for (const auto& [n, p] : kNames)
    if (n == name) return p;
  return std::nullopt;
}

namespace {

bool is_integer(std::optional<Primitive> p) {
  return p && (*p == Primitive::kInt8 || *p == Primitive::kInt16 || *p == Primitive::kInt32 ||
               *p == Primitive::kInt64);
}

struct Token {
  std::string text;
  int line = 0;
};

// Splits .lcm text into words and one-character punctuation, dropping comments.
class Lexer {
 public:
  Lexer(std::string_view text, std::string_view source) : source_(source) {
    std::size_t i = 0;
    int line = 1;
    while (i < text.size()) {
      const char c = text[i];
      if (c == '\n') { ++line; ++i; continue; }
      if (std::isspace(static_cast<unsigned char>(c))) { ++i; continue; }
      if (text.substr(i, 2) == "//") {
        while (i < text.size() && text[i] != '\n') ++i;
        continue;
      }
      if (text.substr(i, 2) == "/*") {
        const std::size_t end = text.find("*/", i + 2);
        if (end == std::string_view::npos) fail(line, "unterminated /* comment");
        line += static_cast<int>(std::count(text.begin() + i, text.begin() + end, '\n'));
        i = end + 2;
        continue;
      }
      if (std::string_view("{}[];,=").find(c) != std::string_view::npos) {
        tokens_.push_back({std::string(1, c), line});
        ++i;
        continue;
      }
      const std::size_t start = i;
      while (i < text.size()) {
        const char d = text[i];
        if (std::isalnum(static_cast<unsigned char>(d)) || d == '_' || d == '.' || d == '-' || d == '+')
          ++i;
        else
          break;
      }
      if (i == start) fail(line, std::string("unexpected character '") + c + "'");
      tokens_.push_back({std::string(text.substr(start, i - start)), line});
    }
  }

  bool done() const { return pos_ >= tokens_.size(); }
  const Token& peek() const {
    if (done()) fail(last_line(), "unexpected end of file");
    return tokens_[pos_];
  }
  Token next() {
    const Token t = peek();
    ++pos_;
    return t;
  }
  void expect(std::string_view what) {
    const Token t = next();
    if (t.text != what) fail(t.line, "expected '" + std::string(what) + "', got '" + t.text + "'");
  }
  bool accept(std::string_view what) {
    if (!done() && tokens_[pos_].text == what) { ++pos_; return true; }
    return false;
  }
  Token identifier(std::string_view what) {
    const Token t = next();
    const bool ok = !t.text.empty() &&
                    (std::isalpha(static_cast<unsigned char>(t.text[0])) || t.text[0] == '_') &&
                    std::all_of(t.text.begin(), t.text.end(), [](char c) {
                      return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.';
                    });
    if (!ok) fail(t.line, "expected " + std::string(what) + ", got '" + t.text + "'");
    return t;
  }
  [[noreturn]] void fail(int line, const std::string& what) const {
    throw ParseError(std::string(source_) + ":" + std::to_string(line) + ": " + what);
  }
  int last_line() const { return tokens_.empty() ? 1 : tokens_.back().line; }

 private:
  std::string source_;
  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
};

void parse_constants(Lexer& lx) {
  lx.identifier("constant type");
  do {
    lx.identifier("constant name");
    lx.expect("=");
    lx.next();  // value: not part of the wire format or the fingerprint
  } while (lx.accept(","));
  lx.expect(";");
}

Struct parse_struct(Lexer& lx, const std::string& package) {
  Struct s;
  s.package = package;
  const Token name = lx.identifier("struct name");
  if (name.text.find('.') != std::string::npos) lx.fail(name.line, "struct name may not contain '.'");
  s.name = name.text;
  lx.expect("{");
  while (!lx.accept("}")) {
    if (lx.accept("const")) { parse_constants(lx); continue; }
    const Token type = lx.identifier("member type");
    do {
      Member m;
      const Token mname = lx.identifier("member name");
      m.name = mname.text;
      for (const Member& other : s.members)
        if (other.name == m.name) lx.fail(mname.line, "duplicate member '" + m.name + "'");
      m.primitive = primitive_from_name(type.text);
      if (m.primitive)
        m.type = type.text;
      else
        m.type = (type.text.find('.') == std::string::npos && !package.empty())
                     ? package + "." + type.text
                     : type.text;
      while (lx.accept("[")) {
        const Token size = lx.next();
        Dimension d;
        d.size = size.text;
        int64_t n = 0;
        const auto [end, ec] = std::from_chars(size.text.data(), size.text.data() + size.text.size(), n);
        if (ec == std::errc() && end == size.text.data() + size.text.size()) {
          if (n <= 0) lx.fail(size.line, "array size must be positive, got " + size.text);
          d.fixed = n;
        } else {
          const auto it = std::find_if(s.members.begin(), s.members.end(),
                                       [&](const Member& o) { return o.name == size.text; });
          if (it == s.members.end() || !it->dims.empty() || !is_integer(it->primitive))
            lx.fail(size.line, "array size '" + size.text +
                                   "' is not an earlier scalar integer member of " + s.name);
          d.variable = true;
        }
        lx.expect("]");
        m.dims.push_back(std::move(d));
      }
      s.members.push_back(std::move(m));
    } while (lx.accept(","));
    lx.expect(";");
  }
  lx.accept(";");
  return s;
}

// lcm-gen: v = ((v << 8) ^ (v >> 55)) + c, on int64 with a signed char c.
int64_t hash_update(int64_t v, char c) {
  const uint64_t u = static_cast<uint64_t>(v);
  const uint64_t mixed = (u << 8) ^ static_cast<uint64_t>(v >> 55);
  return static_cast<int64_t>(mixed + static_cast<uint64_t>(static_cast<int64_t>(c)));
}

int64_t hash_string_update(int64_t v, std::string_view s) {
  v = hash_update(v, static_cast<char>(s.size()));
  for (const char c : s) v = hash_update(v, c);
  return v;
}

}  // namespace

std::vector<Struct> parse(std::string_view text, std::string_view source_name) {
  Lexer lx(text, source_name);
  std::string package;
  std::vector<Struct> out;
  if (lx.accept("package")) {
    package = lx.identifier("package name").text;
    lx.expect(";");
  }
  while (!lx.done()) {
    const Token kw = lx.next();
    if (kw.text == "struct")
      out.push_back(parse_struct(lx, package));
    else
      lx.fail(kw.line, "expected 'struct', got '" + kw.text + "' (enums are not supported)");
  }
  if (out.empty()) lx.fail(lx.last_line(), "no struct defined");
  return out;
}

int64_t base_hash(const Struct& s) {
  int64_t v = 0x12345678;
  for (const Member& m : s.members) {
    v = hash_string_update(v, m.name);
    // Only primitives hash their type name: a nested type contributes its
    // own hash instead, so renaming a struct keeps the fingerprint.
    if (m.primitive) v = hash_string_update(v, m.type);
    v = hash_update(v, static_cast<char>(m.dims.size()));
    for (const Dimension& d : m.dims) {
      v = hash_update(v, d.variable ? 1 : 0);  // lcm-gen: LCM_CONST = 0, LCM_VAR = 1
      v = hash_string_update(v, d.size);
    }
  }
  return v;
}

void Registry::add_text(std::string_view text, std::string_view source_name) {
  for (Struct& s : parse(text, source_name)) {
    if (structs_.count(s.full_name()))
      throw ParseError(std::string(source_name) + ": struct " + s.full_name() + " defined twice");
    add(std::move(s));
  }
}

void Registry::add(Struct s) {
  const std::string name = s.full_name();
  structs_.insert_or_assign(name, std::move(s));
  fingerprints_.clear();
  by_fingerprint_.clear();
}

uint64_t Registry::compute_hash(const Struct& s, std::vector<const Struct*>& parents) const {
  if (std::find(parents.begin(), parents.end(), &s) != parents.end()) return 0;
  parents.push_back(&s);
  uint64_t hash = static_cast<uint64_t>(base_hash(s));
  for (const Member& m : s.members)
    if (!m.primitive) hash += compute_hash(*find(m.type), parents);
  parents.pop_back();
  return (hash << 1) + ((hash >> 63) & 1);
}

void Registry::finalize() {
  fingerprints_.clear();
  by_fingerprint_.clear();
  for (const auto& [name, s] : structs_)
    for (const Member& m : s.members)
      if (!m.primitive && !find(m.type))
        throw ParseError("struct " + name + ": member '" + m.name + "' has unknown type " + m.type);
  for (const auto& [name, s] : structs_) {
    std::vector<const Struct*> parents;
    const uint64_t fp = compute_hash(s, parents);
    fingerprints_.emplace(name, fp);
    by_fingerprint_.emplace(fp, &s);
  }
}

const Struct* Registry::find(std::string_view full_name) const {
  const auto it = structs_.find(full_name);
  return it == structs_.end() ? nullptr : &it->second;
}

const Struct* Registry::find_by_fingerprint(uint64_t fingerprint) const {
  const auto [lo, hi] = by_fingerprint_.equal_range(fingerprint);
  if (lo == hi || std::next(lo) != hi) return nullptr;
  return lo->second;
}

uint64_t Registry::fingerprint(std::string_view full_name) const {
  const auto it = fingerprints_.find(full_name);
  if (it == fingerprints_.end())
    throw std::out_of_range("no fingerprint for " + std::string(full_name) + " (unknown, or not finalized)");
  return it->second;
}

std::vector<std::string> Registry::names() const {
  std::vector<std::string> out;
  for (const auto& [name, s] : structs_) out.push_back(name);
  return out;
}

}  // namespace ssm::logger::lcm_schema
