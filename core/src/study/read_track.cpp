#include <railvib/study/sections.hpp>

namespace railvib::study {

track::TrackConfig read_track(const Table& t) {
  track::TrackConfig c;
  const auto sleepers = t.integer("sleepers");
  if (sleepers < 3 || sleepers > 1000000) t.fail("sleepers", "must be between 3 and 1000000");
  c.sleepers = static_cast<int>(sleepers);
  c.spacing_m = t.positive("spacing");
  const auto epb = t.integer_or("elements_per_bay", 2);
  if (epb < 1 || epb > 64) t.fail("elements_per_bay", "must be between 1 and 64");
  c.elements_per_bay = static_cast<int>(epb);
  const auto nt = t.integer_or("transition_sleepers", 10);
  if (nt < 0 || 2 * nt >= c.sleepers) t.fail("transition_sleepers", "must be >= 0 and leave flexible sleepers between the two transition zones");
  c.transition_sleepers = static_cast<int>(nt);

  const auto rail = t.table("rail");
  c.rail.E_pa = rail.positive("E");
  c.rail.I_m4 = rail.positive("I");
  c.rail.rho_kg_m3 = rail.positive("rho");
  c.rail.A_m2 = rail.positive("A");
  rail.finish();

  const auto pad = t.table("railpad");
  c.railpad.k_n_m = pad.positive("k");
  c.railpad.c_ns_m = pad.non_negative_or("c", 0);
  pad.finish();

  const auto sl = t.table("sleeper");
  c.sleeper_mass_kg = sl.positive("mass");
  c.sleeper_length_m = sl.positive_or("length", 0);
  c.sleeper_width_m = sl.positive_or("width", 0);
  if (c.sleeper_width_m > c.spacing_m) sl.fail("width", "wider than the sleeper spacing");
  sl.finish();

  const auto b = t.table("ballast");
  c.ballast.k_n_m = b.positive("k");
  c.ballast.c_ns_m = b.non_negative_or("c", 0);
  b.finish();

  t.finish();
  return c;
}

}  // namespace railvib::study
