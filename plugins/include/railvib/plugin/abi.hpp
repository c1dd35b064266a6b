// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The plugin ABI: what a railvib plugin library exports.
//
// A plugin is a shared library (CMake MODULE, built with railvib_add_plugin)
// that exports exactly one C symbol, `railvib_plugin_entry`, returning a
// pointer to a static descriptor. The host reads `abi_version` first and
// refuses a library built against another ABI, then one built with another
// standard library, Eigen or alignment (the build signature); then it checks `kind` and
// `name`, and calls `create` to make objects. Every object made by a plugin
// keeps the library loaded while it lives.
//
// Write a plugin with the macro of its kind (foundation.hpp, integrator.hpp):
//
//   RAILVIB_FOUNDATION_PLUGIN("my-soil", "1.0.0", "one line for `railvib plugins`", MySoil)
//
// where MySoil has a constructor MySoil(const railvib::Parameters&), or
// MySoil(const railvib::Parameters&, const railvib::PluginContext&) when it
// needs what the host knows of the site (context.hpp).
#include <cstddef>
#include <type_traits>

#include <Eigen/Core>

#include <railvib/core/parameters.hpp>
#include <railvib/plugin/context.hpp>

namespace railvib::sdk {

/// Bumped whenever a plugin interface (Foundation, Integrator, the
/// descriptor, PluginContext, DynamicSystem, …) changes. 2: create() takes a
/// PluginContext (the soil and footprint, typed) instead of reserved dotted
/// parameters, and DynamicSystem gained make_stage_solver, force_scale and
/// dof_name (implicit stages, docs/integrators.md). 3: the descriptor ends
/// with the build signature (railvib_build_signature) the host compares. 4:
/// the SDK's types are in one namespace, railvib::sdk (their former names
/// are aliases), so their mangled names, and those of the exceptions a
/// plugin throws, changed.
inline constexpr int kAbiVersion = 4;

enum class Kind : int { foundation = 1, integrator = 2 };

inline const char* kind_name(int kind) {
  switch (kind) {
    case static_cast<int>(Kind::foundation): return "foundation";
    case static_cast<int>(Kind::integrator): return "integrator";
    default: return "unknown";
  }
}

namespace detail {
/// Makes a TYPE from its parameters, and the context if its constructor takes one.
template <class Type>
Type* make(const Parameters& parameters, const PluginContext* context) {
  if constexpr (std::is_constructible_v<Type, const Parameters&, const PluginContext&>) {
    return new Type(parameters, context != nullptr ? *context : PluginContext{});
  } else {
    return new Type(parameters);
  }
}
}  // namespace detail

}  // namespace railvib::sdk

extern "C" {
/// What a library was built with, as far as it decides whether C++ objects
/// (std::string, std::vector, Eigen matrices, exceptions) can cross between
/// host and plugin. Filled by railvib_build_signature_here() in the plugin's
/// own translation unit; the host compares it with its own (docs/plugins.md).
struct railvib_build_signature {
  const char* compiler;            ///< "gcc", "clang", … (informational with its version)
  int compiler_major, compiler_minor, compiler_patch;
  const char* standard_library;    ///< "libstdc++" or "libc++"
  long standard_library_version;   ///< __GLIBCXX__ (a date) or _LIBCPP_VERSION
  int cxx11_string_abi;            ///< _GLIBCXX_USE_CXX11_ABI (libstdc++), else −1
  int eigen_world, eigen_major, eigen_minor;
  int eigen_max_align_bytes;         ///< EIGEN_MAX_ALIGN_BYTES
  int eigen_max_static_align_bytes;  ///< EIGEN_MAX_STATIC_ALIGN_BYTES
  int eigen_dont_align;              ///< EIGEN_DONT_ALIGN or EIGEN_DONT_ALIGN_STATICALLY defined
  int eigen_dont_vectorize;          ///< EIGEN_DONT_VECTORIZE defined
  int sizeof_double, sizeof_size_t, sizeof_pointer;
};
}

namespace railvib::sdk {

/// The signature of the translation unit that expands this (inline on
/// purpose: each library evaluates the macros with its own compiler flags).
inline railvib_build_signature build_signature_here() {
  railvib_build_signature s{};
#if defined(__clang__)
  s.compiler = "clang";
  s.compiler_major = __clang_major__, s.compiler_minor = __clang_minor__, s.compiler_patch = __clang_patchlevel__;
#elif defined(__GNUC__)
  s.compiler = "gcc";
  s.compiler_major = __GNUC__, s.compiler_minor = __GNUC_MINOR__, s.compiler_patch = __GNUC_PATCHLEVEL__;
#else
  s.compiler = "unknown";
#endif
#if defined(_LIBCPP_VERSION)
  s.standard_library = "libc++";
  s.standard_library_version = _LIBCPP_VERSION;
  s.cxx11_string_abi = -1;
#elif defined(__GLIBCXX__)
  s.standard_library = "libstdc++";
  s.standard_library_version = __GLIBCXX__;
  s.cxx11_string_abi = _GLIBCXX_USE_CXX11_ABI;
#else
  s.standard_library = "unknown";
  s.cxx11_string_abi = -1;
#endif
  s.eigen_world = EIGEN_WORLD_VERSION, s.eigen_major = EIGEN_MAJOR_VERSION, s.eigen_minor = EIGEN_MINOR_VERSION;
  s.eigen_max_align_bytes = EIGEN_MAX_ALIGN_BYTES;
  s.eigen_max_static_align_bytes = EIGEN_MAX_STATIC_ALIGN_BYTES;
#if defined(EIGEN_DONT_ALIGN) || defined(EIGEN_DONT_ALIGN_STATICALLY)
  s.eigen_dont_align = 1;
#endif
#if defined(EIGEN_DONT_VECTORIZE)
  s.eigen_dont_vectorize = 1;
#endif
  s.sizeof_double = sizeof(double), s.sizeof_size_t = sizeof(std::size_t), s.sizeof_pointer = sizeof(void*);
  return s;
}

}  // namespace railvib::sdk

// The names before the SDK had one namespace (issue 22), for existing plugins and code.
namespace railvib::plugin {
using sdk::kAbiVersion;
using sdk::Kind;
using sdk::kind_name;
using sdk::build_signature_here;
namespace detail = sdk::detail;
}  // namespace railvib::plugin

extern "C" {
/// The descriptor a plugin exports (layout frozen for a given abi_version).
struct railvib_plugin_descriptor {
  int abi_version;        ///< railvib::sdk::kAbiVersion the plugin was built with
  int kind;               ///< railvib::sdk::Kind
  const char* name;       ///< the name studies use, e.g. "clm"
  const char* version;    ///< the plugin's own version, e.g. "1.0.0"
  const char* summary;    ///< one line for `railvib plugins`
  /// Makes an object of the plugin's kind from its study-file section and
  /// the host's context (never null). Returns a pointer to railvib::Foundation
  /// or railvib::Integrator (by `kind`), owned by the caller and released with
  /// `destroy`. May throw railvib::InputError.
  void* (*create)(const railvib::sdk::Parameters* parameters, const railvib::sdk::PluginContext* context);
  void (*destroy)(void* object);
  /// What the plugin was built with (ABI 3); the host refuses a library whose
  /// signature differs from its own where it matters, saying what differs.
  railvib_build_signature build;
};

using railvib_plugin_entry_fn = const railvib_plugin_descriptor* (*)();
}

#define RAILVIB_PLUGIN_ENTRY_SYMBOL "railvib_plugin_entry"

#define RAILVIB_DEFINE_PLUGIN_(KIND, BASE, NAME, VERSION, SUMMARY, TYPE)                                  \
  extern "C" __attribute__((visibility("default"))) const railvib_plugin_descriptor* railvib_plugin_entry() { \
    static const railvib_plugin_descriptor descriptor{                                                      \
        ::railvib::sdk::kAbiVersion, static_cast<int>(KIND), NAME, VERSION, SUMMARY,                     \
        [](const ::railvib::sdk::Parameters* p, const ::railvib::sdk::PluginContext* c) -> void* {                     \
          return static_cast<BASE*>(::railvib::sdk::detail::make<TYPE>(*p, c));                          \
        },                                                                                                  \
        [](void* object) { delete static_cast<BASE*>(object); },                                            \
        ::railvib::sdk::build_signature_here()};                                                         \
    return &descriptor;                                                                                     \
  }
