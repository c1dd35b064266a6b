#pragma once
// The plugin ABI: what a railvib plugin library exports.
//
// A plugin is a shared library (CMake MODULE, built with railvib_add_plugin)
// that exports exactly one C symbol, `railvib_plugin_entry`, returning a
// pointer to a static descriptor. The host reads `abi_version` first and
// refuses a library built against another ABI; then it checks `kind` and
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
#include <type_traits>

#include <railvib/core/parameters.hpp>
#include <railvib/plugin/context.hpp>

namespace railvib::plugin {

/// Bumped whenever a plugin interface (Foundation, Integrator, the
/// descriptor, PluginContext, DynamicSystem, …) changes. 2: create() takes a
/// PluginContext (the soil and footprint, typed) instead of reserved dotted
/// parameters, and DynamicSystem gained make_stage_solver, force_scale and
/// dof_name (implicit stages, docs/integrators.md).
inline constexpr int kAbiVersion = 2;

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

}  // namespace railvib::plugin

extern "C" {
/// The descriptor a plugin exports (layout frozen for a given abi_version).
struct railvib_plugin_descriptor {
  int abi_version;        ///< railvib::plugin::kAbiVersion the plugin was built with
  int kind;               ///< railvib::plugin::Kind
  const char* name;       ///< the name studies use, e.g. "clm"
  const char* version;    ///< the plugin's own version, e.g. "1.0.0"
  const char* summary;    ///< one line for `railvib plugins`
  /// Makes an object of the plugin's kind from its study-file section and
  /// the host's context (never null). Returns a pointer to railvib::Foundation
  /// or railvib::Integrator (by `kind`), owned by the caller and released with
  /// `destroy`. May throw railvib::InputError.
  void* (*create)(const railvib::Parameters* parameters, const railvib::PluginContext* context);
  void (*destroy)(void* object);
};

using railvib_plugin_entry_fn = const railvib_plugin_descriptor* (*)();
}

#define RAILVIB_PLUGIN_ENTRY_SYMBOL "railvib_plugin_entry"

#define RAILVIB_DEFINE_PLUGIN_(KIND, BASE, NAME, VERSION, SUMMARY, TYPE)                                  \
  extern "C" __attribute__((visibility("default"))) const railvib_plugin_descriptor* railvib_plugin_entry() { \
    static const railvib_plugin_descriptor descriptor{                                                      \
        ::railvib::plugin::kAbiVersion, static_cast<int>(KIND), NAME, VERSION, SUMMARY,                     \
        [](const ::railvib::Parameters* p, const ::railvib::PluginContext* c) -> void* {                     \
          return static_cast<BASE*>(::railvib::plugin::detail::make<TYPE>(*p, c));                          \
        },                                                                                                  \
        [](void* object) { delete static_cast<BASE*>(object); }};                                           \
    return &descriptor;                                                                                     \
  }
