#pragma once
// Errors and invariants. Two kinds of failure, kept apart as in Drake:
//  - a user error (bad study file, bad option, missing plugin, a NaN in a run)
//    is thrown as an exception carrying where it came from, for a clear
//    message and a non-zero exit;
//  - a broken internal invariant is a bug: RAILVIB_ASSERT aborts loudly.
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <utility>

// Exported so that a plugin's throw and the host's catch agree on the type
// (plugins are built with hidden visibility).
#define RAILVIB_EXCEPTION_API __attribute__((visibility("default")))

namespace railvib {

/// Where a value came from: a file with line and column (1-based), or a
/// pseudo-source such as "--set track.sleepers" (line 0).
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;

  [[nodiscard]] std::string str() const {
    if (file.empty()) return "<input>";
    if (line <= 0) return file;
    return file + ":" + std::to_string(line) + ":" + std::to_string(column);
  }
};

/// A user error in an input: names the place, the key and the reason.
/// what() reads "study.toml:12:5: track.spacing: must be > 0 (got -0.6)".
class RAILVIB_EXCEPTION_API InputError : public std::runtime_error {
 public:
  InputError(SourceLocation where, std::string key, std::string reason)
      : std::runtime_error(compose(where, key, reason)),
        where_(std::move(where)),
        key_(std::move(key)),
        reason_(std::move(reason)) {}

  [[nodiscard]] const SourceLocation& where() const noexcept { return where_; }
  [[nodiscard]] const std::string& key() const noexcept { return key_; }
  [[nodiscard]] const std::string& reason() const noexcept { return reason_; }

 private:
  static std::string compose(const SourceLocation& w, const std::string& k, const std::string& r) {
    std::string s = w.str() + ": ";
    if (!k.empty()) s += k + ": ";
    return s + r;
  }
  SourceLocation where_;
  std::string key_;
  std::string reason_;
};

/// A plugin could not be found, loaded, or made the object asked for.
class RAILVIB_EXCEPTION_API PluginError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A computation failed for a reason the user can act on (singular matrix,
/// a non-finite value appearing in a run, an unstable step).
class RAILVIB_EXCEPTION_API NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

[[noreturn]] inline void assertion_failed(const char* expr, const char* file, int line, const char* msg) {
  std::fprintf(stderr, "railvib: internal error: %s:%d: assertion '%s' failed: %s\n", file, line, expr, msg);
  std::abort();
}

}  // namespace railvib

/// Internal invariant (a bug if false); active in every build type.
#define RAILVIB_ASSERT(cond, msg) \
  ((cond) ? static_cast<void>(0) : ::railvib::assertion_failed(#cond, __FILE__, __LINE__, msg))
