// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Parameters: one flat section of a study file (e.g. [foundation]) as a
// plugin sees it. Values remember where they came from, reads are typed and
// checked, and after construction the host asks whether every key was used
// (an unknown key is an error, reported at its own line with the nearest
// key the plugin asked for, core/keys.hpp). A plugin that states its keys
// first (expect_keys) has a typo reported before any "missing" error.
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include <railvib/core/error.hpp>
#include <railvib/core/keys.hpp>

namespace railvib::sdk {

class Parameters {
 public:
  using Value = std::variant<bool, std::int64_t, double, std::string, std::vector<double>>;

  struct Entry {
    Value value;
    SourceLocation where;
  };

  Parameters() = default;
  /// `section` prefixes keys in messages ("foundation" gives "foundation.k").
  Parameters(std::string section, SourceLocation where) : section_(std::move(section)), where_(std::move(where)) {}

  void set(const std::string& key, Value value, SourceLocation where = {}) {
    entries_[key] = Entry{std::move(value), std::move(where)};
  }

  [[nodiscard]] bool has(const std::string& key) const { return entries_.count(key) != 0; }

  /// States every key this section may hold; throws InputError for the first
  /// other key (in the file's order), naming the nearest of `keys`. Call it
  /// before reading, so that a typo (`kk = 40e6`) is not reported as the key
  /// it stands for being missing.
  void expect_keys(const std::vector<std::string>& keys) const {
    for (const auto& k : keys) known_.insert(k);
    const std::pair<const std::string, Entry>* first = nullptr;
    for (const auto& e : entries_) {
      if (known_.count(e.first) != 0) continue;
      const auto& w = e.second.where;
      if (first == nullptr || std::pair(w.line, w.column) < std::pair(first->second.where.line, first->second.where.column))
        first = &e;
    }
    if (first != nullptr) throw_unknown(first->first);
  }
  [[nodiscard]] const std::string& section() const noexcept { return section_; }
  [[nodiscard]] const std::map<std::string, Entry>& entries() const noexcept { return entries_; }

  /// A required finite number (integer or float in the file).
  [[nodiscard]] double number(const std::string& key) const {
    if (!has(key)) fail_missing(key, "a number");
    return as_number(key);
  }
  [[nodiscard]] double number_or(const std::string& key, double fallback) const {
    ask(key);
    return has(key) ? as_number(key) : fallback;
  }
  [[nodiscard]] std::optional<double> optional_number(const std::string& key) const {
    ask(key);
    if (!has(key)) return std::nullopt;
    return as_number(key);
  }
  [[nodiscard]] std::int64_t integer_or(const std::string& key, std::int64_t fallback) const {
    ask(key);
    if (!has(key)) return fallback;
    mark(key);
    const auto& e = entries_.at(key);
    if (const auto* i = std::get_if<std::int64_t>(&e.value)) return *i;
    fail(key, "must be an integer");
  }
  [[nodiscard]] std::string string_or(const std::string& key, const std::string& fallback) const {
    ask(key);
    if (!has(key)) return fallback;
    mark(key);
    const auto& e = entries_.at(key);
    if (const auto* s = std::get_if<std::string>(&e.value)) return *s;
    fail(key, "must be a string");
  }
  [[nodiscard]] std::vector<double> numbers(const std::string& key) const {
    if (!has(key)) fail_missing(key, "an array of numbers");
    mark(key);
    const auto& e = entries_.at(key);
    if (const auto* v = std::get_if<std::vector<double>>(&e.value)) return *v;
    fail(key, "must be an array of numbers");
  }

  /// Location of a key (or of the section when the key is absent).
  [[nodiscard]] SourceLocation where(const std::string& key) const {
    auto it = entries_.find(key);
    return it == entries_.end() ? where_ : it->second.where;
  }
  [[nodiscard]] std::string qualified(const std::string& key) const {
    return section_.empty() ? key : section_ + "." + key;
  }

  /// Throws an InputError at the key's location.
  [[noreturn]] void fail(const std::string& key, const std::string& reason) const {
    throw InputError(where(key), qualified(key), reason);
  }

  /// Throws for the first key nobody read, naming the nearest key that was
  /// asked for (read, or looked up and absent).
  void require_all_used() const {
    for (const auto& [key, entry] : entries_) {
      if (used_.count(key) == 0) throw_unknown(key);
    }
  }

  /// The required key whose absence made the reader fail ("" if none).
  [[nodiscard]] const std::string& missing_key() const noexcept { return missing_; }
  /// Keys present that nobody has read so far.
  [[nodiscard]] std::vector<std::string> unread_keys() const {
    std::vector<std::string> out;
    for (const auto& e : entries_)
      if (used_.count(e.first) == 0) out.push_back(e.first);
    return out;
  }
  /// The InputError for `key`, present but not one this section takes.
  [[noreturn]] void throw_unknown(const std::string& key) const {
    std::vector<keys::Candidate> valid;
    for (const auto& k : known_)
      if (k != key) valid.push_back({k, false});
    throw InputError(where(key), qualified(key),
                     keys::unknown_key_reason(key, false, "[" + section_ + "]", valid));
  }

 private:
  void mark(const std::string& key) const {
    used_.insert(key);
    known_.insert(key);
  }
  void ask(const std::string& key) const { known_.insert(key); }
  double as_number(const std::string& key) const {
    mark(key);
    const auto& e = entries_.at(key);
    double v = 0;
    if (const auto* d = std::get_if<double>(&e.value)) v = *d;
    else if (const auto* i = std::get_if<std::int64_t>(&e.value)) v = static_cast<double>(*i);
    else fail(key, "must be a number");
    if (!std::isfinite(v)) fail(key, "must be finite");
    return v;
  }
  [[noreturn]] void fail_missing(const std::string& key, const char* what) const {
    ask(key);
    missing_ = key;
    throw InputError(where_, qualified(key), std::string("missing: expected ") + what);
  }

  std::string section_;
  SourceLocation where_;
  std::map<std::string, Entry> entries_;
  mutable std::set<std::string> used_;
  mutable std::set<std::string> known_;  // asked for, present or not, and expect_keys()
  mutable std::string missing_;
};

/// Checks used by parameter readers; each throws InputError naming the key.
inline double require_positive(const Parameters& p, const std::string& key, double v) {
  if (!(v > 0)) {
    std::ostringstream s;
    s << "must be > 0 (got " << v << ")";
    p.fail(key, s.str());
  }
  return v;
}
inline double require_non_negative(const Parameters& p, const std::string& key, double v) {
  if (!(v >= 0)) {
    std::ostringstream s;
    s << "must be >= 0 (got " << v << ")";
    p.fail(key, s.str());
  }
  return v;
}

}  // namespace railvib::sdk

// The names before the SDK had one namespace (issue 22), for existing plugins and code.
namespace railvib {
using sdk::Parameters;
using sdk::require_positive;
using sdk::require_non_negative;
}  // namespace railvib
