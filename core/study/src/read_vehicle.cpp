// SPDX-License-Identifier: BSD-3-Clause
#include <railvib/study/sections.hpp>

#include <algorithm>
#include <cmath>
#include <map>

#include "validated.hpp"

namespace railvib::study {

using namespace railvib::vehicle;

namespace {

const detail::FieldKeys kVehicleKeys{
    "VehicleConfig",
    {{"speed_m_s", "speed_kmh"}, {"wheel_radius_m", "wheel_radius"}, {"hertz_constant_n_m1_5", "hertz_constant"}}};
const detail::FieldKeys kHertzKeys{"HertzGeometry",
                                   {{"wheel_radius_m", "wheel_radius"},
                                    {"wheel_profile_radius_m", "wheel_profile_radius"},
                                    {"rail_head_radius_m", "rail_head_radius"},
                                    {"young_modulus_pa", "young_modulus"},
                                    {"poisson_ratio", "poisson_ratio"}}};

Suspension read_suspension(const Table& t) {
  Suspension s;
  s.stiffness_n_m = t.positive("k");
  s.damping_ns_m = t.non_negative_or("c", 0);
  t.finish();
  return s;
}

std::string read_name(const Table& t, std::map<std::string, std::string>& seen, const std::string& kind) {
  const std::string name = t.string("name");
  if (name.empty()) t.fail("name", "must not be empty");
  if (auto it = seen.find(name); it != seen.end()) t.fail("name", "duplicate name '" + name + "' (already used by " + it->second + ")");
  seen[name] = kind + " " + t.where("name").str();
  return name;
}

/// The keys a bogie type and a carbody share: where, name, mass, pitch inertia.
template <class Body>
Body read_rigid_body(const Table& t, std::map<std::string, std::string>& seen, const std::string& kind) {
  Body b;
  b.where = t.where();
  b.name = read_name(t, seen, kind);
  b.mass_kg = t.positive("mass");
  b.pitch_inertia_kg_m2 = t.positive("pitch_inertia");
  return b;
}

}  // namespace

const KeySchema& composition_keys() {
  static const KeySchema k{{{"", {"name", "bogie_types", "carbodies", "bogies"}},
                            {"bogie_types[]", {"name", "mass", "pitch_inertia", "wheelset_mass", "wheelsets", "primary", "secondary"}},
                            {"bogie_types[].primary", {"k", "c"}},
                            {"bogie_types[].secondary", {"k", "c"}},
                            {"carbodies[]", {"name", "mass", "pitch_inertia", "x"}},
                            {"bogies[]", {"name", "type", "x", "carbodies"}}}};
  return k;
}

const KeySchema& vehicle_keys() {
  static const KeySchema k = [] {
    KeySchema s{{{"", {"model", "speed_kmh", "wheel_radius", "hertz_constant", "wheel_profile_radius", "rail_head_radius",
                       "young_modulus", "poisson_ratio", "preset", "composition_file", "composition"}}}};
    for (auto& e : composition_keys().under("composition").tables) s.tables.push_back(e);
    return s;
  }();
  return k;
}

Composition read_composition(const Table& t, double wheel_radius_m) {
  t.check_keys(composition_keys());
  Composition c;
  c.name = t.string_or("name", "");
  std::map<std::string, std::string> types_seen, names_seen;
  const auto type_tables = t.tables("bogie_types");
  for (const auto& tt : type_tables) {
    auto b = read_rigid_body<BogieType>(tt, types_seen, "bogie type");
    b.wheelset_mass_kg = tt.positive("wheelset_mass");
    b.wheelset_offsets_m = tt.numbers("wheelsets");
    if (b.wheelset_offsets_m.size() < 2) tt.fail("wheelsets", "a bogie needs at least two wheelsets (positions from its centre, m)");
    for (std::size_t i = 0; i < b.wheelset_offsets_m.size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        if (b.wheelset_offsets_m[i] == b.wheelset_offsets_m[j]) tt.fail("wheelsets", "two wheelsets at the same position");
    b.primary = read_suspension(tt.table("primary"));
    b.secondary = read_suspension(tt.table("secondary"));
    tt.finish();
    c.bogie_types.push_back(std::move(b));
  }
  const auto carbody_tables = t.tables("carbodies");
  for (const auto& ct : carbody_tables) {
    auto k = read_rigid_body<Carbody>(ct, names_seen, "carbody");
    k.x_m = ct.number("x");
    ct.finish();
    c.carbodies.push_back(std::move(k));
  }
  const auto bogie_tables = t.tables("bogies");
  for (const auto& bt : bogie_tables) {
    Bogie b;
    b.where = bt.where();
    b.name = read_name(bt, names_seen, "bogie");
    const std::string type = bt.string("type");
    auto it = std::find_if(c.bogie_types.begin(), c.bogie_types.end(), [&](const BogieType& x) { return x.name == type; });
    if (it == c.bogie_types.end()) {
      std::string known;
      for (const auto& x : c.bogie_types) known += (known.empty() ? "" : ", ") + x.name;
      bt.fail("type", "no bogie type named '" + type + "' (bogie_types: " + known + ")");
    }
    b.type = static_cast<int>(it - c.bogie_types.begin());
    b.x_m = bt.number("x");
    for (const auto& name : bt.strings("carbodies")) {
      auto ci = std::find_if(c.carbodies.begin(), c.carbodies.end(), [&](const Carbody& x) { return x.name == name; });
      if (ci == c.carbodies.end()) {
        bt.fail("carbodies", "secondary suspension of bogie '" + b.name + "' attached to '" + name +
                                 "', which is not a carbody of this composition");
      }
      const int idx = static_cast<int>(ci - c.carbodies.begin());
      if (std::find(b.carbodies.begin(), b.carbodies.end(), idx) != b.carbodies.end())
        bt.fail("carbodies", "carbody '" + name + "' listed twice");
      b.carbodies.push_back(idx);
    }
    bt.finish();
    c.bogies.push_back(std::move(b));
  }
  t.finish();
  check_structure(c, wheel_radius_m, [&](CompositionPart p, std::size_t i, const std::string& key, const std::string& reason) {
    const auto& tabs = p == CompositionPart::bogie_type ? type_tables : (p == CompositionPart::carbody ? carbody_tables : bogie_tables);
    if (tabs.empty()) t.fail(p == CompositionPart::carbody ? "carbodies" : "bogies", reason);
    tabs[i].fail(key, reason);
  });
  return c;
}

VehicleConfig read_vehicle(const Table& t, const Document& doc) {
  t.check_keys(vehicle_keys());
  VehicleConfig c;
  c.where = t.where();
  const std::string model = t.string_or("model", "C");
  if (model == "A") c.model = ModelKind::A;
  else if (model == "C") c.model = ModelKind::C;
  else t.fail("model", "must be \"A\" (bounce-only lumped masses) or \"C\" (bounce + pitch), got \"" + model + "\"");
  // Checked here, in the file's unit (the struct holds m/s).
  c.speed_m_s = t.non_negative_or("speed_kmh", 0) / 3.6;
  c.wheel_radius_m = t.number_or("wheel_radius", c.wheel_radius_m);

  c.hertz.wheel_radius_m = c.wheel_radius_m;
  const char* radius_keys[] = {"wheel_profile_radius", "rail_head_radius", "young_modulus", "poisson_ratio"};
  if (auto k = t.optional_number("hertz_constant")) {
    for (const char* key : radius_keys)
      if (t.has(key)) t.fail(key, "not used: hertz_constant is given (remove one of the two)");
    c.hertz_constant_n_m1_5 = *k;
  } else {
    c.hertz.wheel_profile_radius_m = t.number_or("wheel_profile_radius", c.hertz.wheel_profile_radius_m);
    c.hertz.rail_head_radius_m = t.number_or("rail_head_radius", c.hertz.rail_head_radius_m);
    c.hertz.young_modulus_pa = t.number_or("young_modulus", c.hertz.young_modulus_pa);
    c.hertz.poisson_ratio = t.number_or("poisson_ratio", c.hertz.poisson_ratio);
    c.hertz_from_radii = true;
    detail::validated(t, {kVehicleKeys, kHertzKeys}, [&] { c.hertz_constant_n_m1_5 = hertz_constant(c.hertz); });
  }

  const bool has_preset = t.has("preset"), has_file = t.has("composition_file"), has_inline = t.has("composition");
  if (int(has_preset) + int(has_file) + int(has_inline) != 1) {
    const char* key = has_preset ? "preset" : (has_file ? "composition_file" : (has_inline ? "composition" : "preset"));
    throw InputError(has_preset || has_file || has_inline ? t.where(key) : t.where(), t.qualified(key),
                     "give exactly one of preset = \"thalys\", composition_file = \"…\" or a [vehicle.composition] table");
  }
  if (has_preset) {
    c.preset = t.string("preset");
    if (c.preset != "thalys") t.fail("preset", "unknown preset \"" + c.preset + "\" (available: thalys)");
    c.composition = thalys_composition();
    // The preset's parts have no place in the study file: a breach (a wheel
    // radius too large for its wheelset spacing) is the study's key's fault.
    check_structure(c.composition, c.wheel_radius_m, [&](CompositionPart, std::size_t, const std::string&, const std::string& reason) {
      t.fail(t.has("wheel_radius") ? "wheel_radius" : "preset", "the preset \"" + c.preset + "\" does not fit: " + reason);
    });
  } else if (has_file) {
    const std::string file = t.string("composition_file");
    const auto path = doc.resolve(file);
    std::shared_ptr<Document> sub;
    try {
      sub = Document::load(path);
    } catch (const InputError& e) {
      if (e.where().line == 0) t.fail("composition_file", "cannot read '" + path.string() + "': " + e.reason());
      throw;
    }
    c.composition = read_composition(sub->root(), c.wheel_radius_m);
    if (c.composition.name.empty()) c.composition.name = path.stem().string();
  } else {
    c.composition = read_composition(t.table("composition"), c.wheel_radius_m);
  }
  t.finish();
  detail::validated(t, {kVehicleKeys, kHertzKeys}, [&] { c.validate(); });
  return c;
}

}  // namespace railvib::study
