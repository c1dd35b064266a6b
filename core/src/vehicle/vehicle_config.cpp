#include <railvib/vehicle/vehicle_config.hpp>

#include <cmath>

namespace railvib::vehicle {

VehicleConfig read_vehicle_config(const study::Table& t, const study::Document& doc) {
  VehicleConfig c;
  c.where = t.where();
  const std::string model = t.string_or("model", "C");
  if (model == "A") c.model = ModelKind::A;
  else if (model == "C") c.model = ModelKind::C;
  else t.fail("model", "must be \"A\" (bounce-only lumped masses) or \"C\" (bounce + pitch), got \"" + model + "\"");
  c.speed_m_s = t.non_negative_or("speed_kmh", 0) / 3.6;
  c.wheel_radius_m = t.positive_or("wheel_radius", c.wheel_radius_m);

  c.hertz.wheel_radius_m = c.wheel_radius_m;
  const char* radius_keys[] = {"wheel_profile_radius", "rail_head_radius", "young_modulus", "poisson_ratio"};
  if (auto k = t.optional_number("hertz_constant")) {
    if (!(*k > 0)) t.fail("hertz_constant", "must be > 0");
    for (const char* key : radius_keys)
      if (t.has(key)) t.fail(key, "not used: hertz_constant is given (remove one of the two)");
    c.hertz_constant_n_m1_5 = *k;
  } else {
    c.hertz.wheel_profile_radius_m = t.positive_or("wheel_profile_radius", c.hertz.wheel_profile_radius_m);
    c.hertz.rail_head_radius_m = t.positive_or("rail_head_radius", c.hertz.rail_head_radius_m);
    c.hertz.young_modulus_pa = t.positive_or("young_modulus", c.hertz.young_modulus_pa);
    c.hertz.poisson_ratio = t.number_or("poisson_ratio", c.hertz.poisson_ratio);
    if (!(c.hertz.poisson_ratio > -1 && c.hertz.poisson_ratio < 0.5)) t.fail("poisson_ratio", "must be in (-1, 0.5)");
    c.hertz_constant_n_m1_5 = hertz_constant(c.hertz);
    c.hertz_from_radii = true;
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
    validate(c.composition, c.wheel_radius_m);
  } else if (has_file) {
    const std::string file = t.string("composition_file");
    const auto path = doc.resolve(file);
    std::shared_ptr<study::Document> sub;
    try {
      sub = study::Document::load(path);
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
  return c;
}

}  // namespace railvib::vehicle
