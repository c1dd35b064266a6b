// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A composition built in code written as the [[vehicle.composition.*]]
// tables of a study file (one key a line, in the reader's order; numbers in
// their shortest round-trip form), so that the test vehicles are typed once
// and read back through the study reader. The composition's name is not
// written (it would need a [vehicle.composition] line of its own).
#include <charconv>
#include <string>

#include <railvib/vehicle/composition.hpp>

namespace railvib::testing {

inline std::string toml_number(double v) {
  char buf[32];
  return {buf, std::to_chars(buf, buf + sizeof buf, v).ptr};
}

inline std::string composition_toml(const vehicle::Composition& c) {
  std::string s;
  auto suspension = [](const vehicle::Suspension& p) {
    return "{ k = " + toml_number(p.stiffness_n_m) + ", c = " + toml_number(p.damping_ns_m) + " }";
  };
  for (const auto& b : c.bogie_types) {
    s += "[[vehicle.composition.bogie_types]]\nname = \"" + b.name + "\"\nmass = " + toml_number(b.mass_kg) +
         "\npitch_inertia = " + toml_number(b.pitch_inertia_kg_m2) + "\nwheelset_mass = " + toml_number(b.wheelset_mass_kg) +
         "\nwheelsets = [";
    for (std::size_t i = 0; i < b.wheelset_offsets_m.size(); ++i) s += (i ? ", " : "") + toml_number(b.wheelset_offsets_m[i]);
    s += "]\nprimary = " + suspension(b.primary) + "\nsecondary = " + suspension(b.secondary) + "\n";
  }
  for (const auto& k : c.carbodies)
    s += "[[vehicle.composition.carbodies]]\nname = \"" + k.name + "\"\nmass = " + toml_number(k.mass_kg) +
         "\npitch_inertia = " + toml_number(k.pitch_inertia_kg_m2) + "\nx = " + toml_number(k.x_m) + "\n";
  for (const auto& b : c.bogies) {
    s += "[[vehicle.composition.bogies]]\nname = \"" + b.name + "\"\ntype = \"" +
         c.bogie_types[static_cast<std::size_t>(b.type)].name + "\"\nx = " + toml_number(b.x_m) + "\ncarbodies = [";
    for (std::size_t i = 0; i < b.carbodies.size(); ++i)
      s += std::string(i ? ", " : "") + "\"" + c.carbodies[static_cast<std::size_t>(b.carbodies[i])].name + "\"";
    s += "]\n";
  }
  return s;
}

}  // namespace railvib::testing
