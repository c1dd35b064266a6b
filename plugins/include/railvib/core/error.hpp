// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Errors and invariants (DESIGN §2). Everything that can go wrong in railvib
// falls in one of four kinds, each with its own type; nothing else leaves the
// library (std::bad_alloc aside):
//
//  - InputError: the caller's input is wrong, and fixing the input fixes it.
//    A study file (file:line:column, the dotted key, the reason), a
//    command-line option, a CSV (file, line, column name), or a struct or
//    argument given in code: then the location is empty and the key names the
//    struct and field ("TrackConfig.sleepers") or the argument. An output
//    folder that cannot be written is an input error on that path.
//  - NumericalError: a computation failed on valid input (a singular matrix,
//    a non-finite value in a run, Newton iterations that do not converge, a
//    fit without a solution). The message says when and where (the time, the
//    DOF, element or frequency) so that the user can change the model or the
//    numerical settings.
//  - PluginError: a plugin could not be found or loaded, or broke its
//    contract (another ABI, the wrong kind, a throw that is not an
//    InputError, no object made). The message names the plugin and its path.
//  - RAILVIB_ASSERT: an internal invariant that only a bug in railvib can
//    break. It aborts with the file and line. It is never the answer to
//    something a caller can pass: those are InputErrors.
//
// The three exception types derive from railvib::Error, so a caller can catch
// everything railvib throws in one place and still tell the kinds apart.
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <utility>

// Exported so that a plugin's throw and the host's catch agree on the type
// (plugins are built with hidden visibility).
#define RAILVIB_EXCEPTION_API __attribute__((visibility("default")))

namespace railvib::sdk {

/// Where a value came from: a file with line and column (1-based), or a
/// pseudo-source such as "--set track.sleepers" (line 0). Empty for values
/// given in code.
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;

  [[nodiscard]] bool empty() const noexcept { return file.empty(); }
  [[nodiscard]] std::string str() const {
    if (file.empty()) return "<input>";
    if (line <= 0) return file;
    return file + ":" + std::to_string(line) + ":" + std::to_string(column);
  }
};

/// Base of every exception railvib throws.
class RAILVIB_EXCEPTION_API Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A user error in an input: names the place, the key and the reason.
/// what() reads "study.toml:12:5: track.spacing: must be > 0 (got -0.6)", or,
/// for a value given in code, "TrackConfig.spacing_m: must be > 0 (got -0.6)".
class RAILVIB_EXCEPTION_API InputError : public Error {
 public:
  InputError(SourceLocation where, std::string key, std::string reason)
      : Error(compose(where, key, reason)), where_(std::move(where)), key_(std::move(key)), reason_(std::move(reason)) {}
  /// A bad field or argument given in code: no location.
  InputError(std::string key, std::string reason) : InputError(SourceLocation{}, std::move(key), std::move(reason)) {}

  [[nodiscard]] const SourceLocation& where() const noexcept { return where_; }
  [[nodiscard]] const std::string& key() const noexcept { return key_; }
  [[nodiscard]] const std::string& reason() const noexcept { return reason_; }

 private:
  static std::string compose(const SourceLocation& w, const std::string& k, const std::string& r) {
    std::string s = w.empty() ? std::string() : w.str() + ": ";
    if (!k.empty()) s += k + ": ";
    return s + r;
  }
  SourceLocation where_;
  std::string key_;
  std::string reason_;
};

/// A computation failed on valid input; the message says when and where.
class RAILVIB_EXCEPTION_API NumericalError : public Error {
 public:
  using Error::Error;
};

/// A plugin could not be found or loaded, or broke its contract; the message
/// names the plugin and its path.
class RAILVIB_EXCEPTION_API PluginError : public Error {
 public:
  using Error::Error;
};

[[noreturn]] inline void assertion_failed(const char* expr, const char* file, int line, const char* msg) {
  std::fprintf(stderr, "railvib: internal error: %s:%d: assertion '%s' failed: %s\n", file, line, expr, msg);
  std::abort();
}

}  // namespace railvib::sdk

// The names before the SDK had one namespace (issue 22), for existing plugins and code.
namespace railvib {
using sdk::SourceLocation;
using sdk::Error;
using sdk::InputError;
using sdk::NumericalError;
using sdk::PluginError;
using sdk::assertion_failed;
}  // namespace railvib

/// Internal invariant (a bug if false); active in every build type. Never for
/// values a caller passes (throw InputError for those).
#define RAILVIB_ASSERT(cond, msg) \
  ((cond) ? static_cast<void>(0) : ::railvib::sdk::assertion_failed(#cond, __FILE__, __LINE__, msg))
