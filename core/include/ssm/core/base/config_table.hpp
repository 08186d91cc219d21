#pragma once
// A configuration section as one table: every key once, with its type, default
// (or "required"), range and meaning. From the one table come the reading
// (every problem by its key path, as config::Reader records it), the
// unknown-key check, the check of values already in a struct (a config built
// in code must pass the rules a file does) and the documented schema (a
// markdown table). A table reads into a struct T; a key binds to a member
// pointer or to an accessor reaching further in, `[](auto& t) -> auto& { return t.a.b; }`.
#include <cmath>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "ssm/core/base/config.hpp"
#include "ssm/core/base/config_schema.hpp"
#include "ssm/core/base/enum_names.hpp"

namespace ssm::config {

template <class T>
class Table : public TableInfo {
 public:
  // A key whose reading and check the caller writes: `read` is called whether
  // or not the key is present (in exactly_one_of: only when it is the one
  // given); `check` ("" when fine) also runs after a read that recorded no
  // problem; `is_set` tells exactly_one_of the key is in use in a struct.
  struct Custom {
    std::string key, type, need, range, doc;
    std::function<void(const Reader&, T&)> read;
    std::function<std::string(const T&)> check = {};
    std::function<bool(const T&)> is_set = {};
  };

  template <class At>
  Table& number(std::string key, At at, Range range, std::string doc) {
    return add_number(std::move(key), at, range, std::move(doc), true);
  }
  // Optional; the default is the member's value in a default-constructed T.
  template <class At>
  Table& number_or(std::string key, At at, Range range, std::string doc) {
    return add_number(std::move(key), at, range, std::move(doc), false);
  }
  template <class At>
  Table& flag(std::string key, At at, std::string doc) {
    return add_flag(std::move(key), at, std::move(doc), true);
  }
  template <class At>
  Table& flag_or(std::string key, At at, std::string doc) {
    return add_flag(std::move(key), at, std::move(doc), false);
  }
  // An optional non-empty string, by default the member's value in a default T.
  template <class At>
  Table& text_or(std::string key, At at, std::string doc) {
    const T d{};
    Op op;
    op.read = [key, at](const Reader& r, T& t) {
      auto& s = std::invoke(at, t);
      s = r.text(key);
      if (s.empty()) r.problem(key, "must not be empty");
    };
    op.check = [key, at](const T& t, const KeyPath& p, Errors& e) {
      if (std::invoke(at, t).empty()) e.add(p.join(key), "must not be empty");
    };
    return add({key, "string", "`" + std::string(std::invoke(at, d)) + "`", "", std::move(doc), nullptr, false},
               std::move(op), false);
  }
  // A required name from an enum's name table.
  template <class At, class E, std::size_t N>
  Table& choice(std::string key, At at, const core::EnumNames<E, N>& names, std::string doc) {
    Op op;
    const std::string bad = "must be one of " + names.joined("|");
    op.read = [key, at, names, bad](const Reader& r, T& t) {
      const std::string s = r.text(key);
      if (const auto v = names.parse(s)) std::invoke(at, t) = *v;
      else if (r.has(key)) r.problem(key, bad + ", got '" + s + "'");
    };
    op.check = [key, at, names, bad](const T& t, const KeyPath& p, Errors& e) {
      if (names.name(std::invoke(at, t)) == "?") e.add(p.join(key), bad);
    };
    return add({key, "one of " + names.joined(", ", "`"), "required", "", std::move(doc), nullptr, false},
               std::move(op));
  }
  // A required list of numbers, each in `each`.
  template <class At>
  Table& numbers(std::string key, At at, Range each, std::string doc) {
    Op op;
    op.read = [key, at, each](const Reader& r, T& t) {
      auto& v = std::invoke(at, t);
      v = r.numbers(key);
      for (std::size_t i = 0; i < v.size(); ++i)
        if (std::string why = each.problem(v[i]); std::isfinite(v[i]) && !why.empty())
          r.problem(element_key(key, i), std::move(why));
    };
    op.check = [key, at, each](const T& t, const KeyPath& p, Errors& e) {
      const auto& v = std::invoke(at, t);
      for (std::size_t i = 0; i < v.size(); ++i)
        if (!each.admits(v[i])) e.add(p.join(element_key(key, i)), each.problem(v[i]));
    };
    const std::string range = each.doc().empty() ? "" : "each " + each.doc();
    return add({key, "list of numbers", "required", range, std::move(doc), nullptr, false}, std::move(op));
  }
  // A nested mapping read by the table `sub` points to (a shared_ptr) into
  // the part of T that `at` gives.
  template <class At, class Ptr>
  Table& section(std::string key, At at, Ptr sub_table, std::string doc, bool required = true) {
    const std::shared_ptr<const typename Ptr::element_type> sub = std::move(sub_table);
    Op op;
    op.read = [key, at, sub](const Reader& r, T& t) {
      if (const Reader c = r.child(key); c.valid()) sub->read(c, std::invoke(at, t));
    };
    op.check = [key, at, sub](const T& t, const KeyPath& p, Errors& e) {
      const KeyPath here{&p, key};
      sub->check(std::invoke(at, t), e, &here);
    };
    return add({key, "mapping", required ? "required" : "optional", "", std::move(doc), sub, false}, std::move(op),
               required);
  }
  // `sub`'s keys stand in this mapping, filling the part of T that `at` gives.
  template <class At, class Ptr>
  Table& inline_keys(At at, Ptr sub_table) {
    const std::shared_ptr<const typename Ptr::element_type> sub = std::move(sub_table);
    Op op;
    op.read = [at, sub](const Reader& r, T& t) { sub->read_keys(r, std::invoke(at, t)); };
    op.check = [at, sub](const T& t, const KeyPath& p, Errors& e) { sub->check(std::invoke(at, t), e, &p); };
    return add({"", "", "", "", "", sub, true}, std::move(op));
  }
  Table& custom(Custom c);
  // Exactly one of two keys of this table: otherwise a problem at `a`.
  Table& exactly_one_of(const std::string& a, const std::string& b);
  // The flag `key` of this table switches the section off: a mapping holding
  // only `key: false` needs no other key, and check() skips a struct with it false.
  template <class At>
  Table& off_switch(const std::string& key, At at) {
    off_switch_ = index_of(key);
    on_ = [at](const T& t) { return static_cast<bool>(std::invoke(at, t)); };
    rows_[off_switch_].doc += " (`" + key + ": false` alone needs no other key)";
    return *this;
  }
  // After reading: derive what is kept from what was read (sort, convert).
  Table& finish(std::function<void(T&)> f) {
    finish_ = std::move(f);
    return *this;
  }
  // A rule over kept values ("" when it holds), checked by check() and after
  // a read that recorded no problem; its problem is recorded at `key`.
  Table& invariant(std::string key, std::function<std::string(const T&)> why) {
    invariants_.push_back({std::move(key), std::move(why)});
    return *this;
  }

  // Reads r's mapping into t: unknown keys, then every key; problems in r.errors().
  void read(const Reader& r, T& t) const {
    reject_unknown(r);
    read_keys(r, t);
  }
  // The same without the unknown-key check (for keys standing in a parent's mapping).
  void read_keys(const Reader& r, T& t) const;
  // The values in t by the same rules, each problem by its key path below `at`.
  void check(const T& t, Errors& errors, const KeyPath* at = nullptr) const;

 private:
  struct Op {
    std::function<void(const Reader&, T&)> read;
    std::function<void(const T&, const KeyPath&, Errors&)> check;  // empty: nothing kept to check
    std::function<bool(const T&)> is_set;                          // differs from a default T's
    bool read_when_absent = true;  // a required key's reader records "missing"
    bool check_after_read = false;
  };
  struct Group {
    std::size_t a, b;
  };
  struct Invariant {
    std::string key;
    std::function<std::string(const T&)> why;
  };
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);

  template <class At>
  Table& add_number(std::string key, At at, Range range, std::string doc, bool required) {
    const T d{};
    const double def = std::invoke(at, d);
    Op op;
    op.read = [key, at, range](const Reader& r, T& t) {
      double& v = std::invoke(at, t);
      v = r.number(key);
      if (std::string why = range.problem(v); std::isfinite(v) && !why.empty()) r.problem(key, std::move(why));
    };
    op.check = [key, at, range](const T& t, const KeyPath& p, Errors& e) {
      if (const double v = std::invoke(at, t); !range.admits(v)) e.add(p.join(key), range.problem(v));
    };
    op.is_set = [at, def](const T& t) { return std::invoke(at, t) != def; };
    return add({key, "number", required ? "required" : format_default(def), range.doc(), std::move(doc), nullptr,
                false},
               std::move(op), required);
  }
  template <class At>
  Table& add_flag(std::string key, At at, std::string doc, bool required) {
    const T d{};
    Op op;
    op.read = [key, at](const Reader& r, T& t) { std::invoke(at, t) = r.flag(key); };
    const bool def = std::invoke(at, d);
    return add({key, "true/false", required ? "required" : (def ? "`true`" : "`false`"), "", std::move(doc),
                nullptr, false},
               std::move(op), required);
  }
  Table& add(Row row, Op op, bool read_when_absent = true) {
    op.read_when_absent = read_when_absent;
    rows_.push_back(std::move(row));
    ops_.push_back(std::move(op));
    return *this;
  }
  const Group* group_of(std::size_t i) const {
    for (const Group& g : groups_)
      if (g.a == i || g.b == i) return &g;
    return nullptr;
  }
  bool is_set(std::size_t i, const T& t) const { return ops_[i].is_set && ops_[i].is_set(t); }

  std::vector<Op> ops_;  // one per row
  std::vector<Group> groups_;
  std::vector<Invariant> invariants_;
  std::function<void(T&)> finish_;
  std::function<bool(const T&)> on_;
  std::size_t off_switch_ = kNone;
};

template <class T>
Table<T>& Table<T>::custom(Custom c) {
  Op op;
  op.read = std::move(c.read);
  if (c.check)
    op.check = [key = c.key, check = std::move(c.check)](const T& t, const KeyPath& p, Errors& e) {
      if (std::string why = check(t); !why.empty()) e.add(p.join(key), std::move(why));
    };
  op.is_set = std::move(c.is_set);
  op.check_after_read = static_cast<bool>(op.check);
  return add({c.key, c.type, c.need, c.range, c.doc, nullptr, false}, std::move(op));
}

template <class T>
Table<T>& Table<T>::exactly_one_of(const std::string& a, const std::string& b) {
  const auto [ia, ib] = pair_rows(a, b);
  groups_.push_back({ia, ib});
  return *this;
}

template <class T>
void Table<T>::read_keys(const Reader& r, T& t) const {
  if (!r.valid()) return;
  const std::size_t before = r.errors().size();
  const auto present = [&](std::size_t i) { return rows_[i].inline_keys || r.has(rows_[i].key); };
  for (std::size_t i = 0; i < ops_.size(); ++i) {
    const Op& op = ops_[i];
    const Group* g = group_of(i);
    if (g && i == g->a && present(g->a) == present(g->b)) r.problem(rows_[g->a].key, one_of_problem(g->a, g->b));
    const bool wanted = g ? present(i) && present(g->a) != present(g->b) : present(i) || op.read_when_absent;
    if (wanted) {
      const std::size_t n = r.errors().size();
      op.read(r, t);
      if (op.check_after_read && r.errors().size() == n) {
        const KeyPath here{nullptr, r.path()};
        op.check(t, here, r.errors());
      }
    }
    // `{enabled: false}` needs nothing else.
    if (i == off_switch_ && !on_(t) && r.node().size() == 1) return;
  }
  if (finish_) finish_(t);
  if (r.errors().size() != before) return;
  for (const Invariant& inv : invariants_)
    if (std::string why = inv.why(t); !why.empty()) r.problem(inv.key, std::move(why));
}

template <class T>
void Table<T>::check(const T& t, Errors& errors, const KeyPath* at) const {
  if (on_ && !on_(t)) return;
  const KeyPath root;
  const KeyPath& p = at ? *at : root;
  for (std::size_t i = 0; i < ops_.size(); ++i)
    if (!group_of(i) && ops_[i].check) ops_[i].check(t, p, errors);
  for (const Group& g : groups_) {
    const bool a = is_set(g.a, t), b = is_set(g.b, t);
    if (a == b)
      errors.add(p.join(rows_[g.a].key), one_of_problem(g.a, g.b));
    else if (const Op& op = ops_[a ? g.a : g.b]; op.check)
      op.check(t, p, errors);
  }
  for (const Invariant& inv : invariants_)
    if (std::string why = inv.why(t); !why.empty()) errors.add(p.join(inv.key), std::move(why));
}

}  // namespace ssm::config
