// SPDX-License-Identifier: BSD-3-Clause
// The campaign's free field is the `freefield` command's and the library's:
// the same ground forces (the campaign's own ground_forces.csv) through
// `railvib freefield --forces` and through propagation::FreeFieldModel on a
// site built here (receivers abreast of sleeper ⌊n/2⌋, DESIGN §3) give the
// campaign's ground_velocity.csv bit for bit. Run on an even and an odd
// sleeper count: with an odd n, n/2 = (n − 1)/2 and an origin error of half
// a sleeper spacing would pass.
#include <catch2/catch.hpp>

#include <cstring>

#include <railvib/io/csv.hpp>
#include <railvib/propagation/free_field.hpp>
#include <railvib/io/run_output.hpp>
#include <railvib/soil/ground_forces.hpp>

#include "study_campaign/short_study.hpp"
#include "support/cli_runner.hpp"

namespace fs = std::filesystem;
using namespace railvib;
using namespace railvib::testing;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void check_campaign_site(int sleepers) {
  ScratchDir dir("campaign-site-" + std::to_string(sleepers));
  std::string study = short_study_toml(kWinkler);
  const std::string from = "sleepers = 60\n";
  REQUIRE(study.find(from) != std::string::npos);
  study.replace(study.find(from), from.size(), "sleepers = " + std::to_string(sleepers) + "\n");
  write_text(dir.path / "W.toml", study);
  write_text(dir.path / "study.toml",
             "format = 1\ntitle = \"site\"\nseeds = 1\nsmooth = false\nfitted_reference = false\n"
             "[[configuration]]\nname = \"W\"\nlabel = \"model A, Winkler\"\nfile = \"W.toml\"\n");
  const std::string options = " --f-max 80 --impulse-duration 1";
  const auto run = run_cli("study '" + (dir.path / "study.toml").string() + "' -o '" + (dir.path / "campaign").string() +
                               "' --no-cache --no-plot --quiet" + options,
                           dir);
  REQUIRE(run.exit_code == 0);
  const fs::path forces_csv = dir.path / "campaign" / "W" / "ground_forces.csv";
  const fs::path campaign_csv = dir.path / "campaign" / "W" / "ground_velocity.csv";
  REQUIRE(fs::exists(forces_csv));
  REQUIRE(fs::exists(campaign_csv));

  // The command on the campaign's forces: the same file, byte for byte.
  const auto ff = run_cli("freefield '" + (dir.path / "W.toml").string() + "' --forces '" + forces_csv.string() + "' -o '" +
                              (dir.path / "freefield").string() + "'" + options,
                          dir);
  REQUIRE(ff.exit_code == 0);
  CHECK(slurp(dir.path / "freefield" / "ground_velocity.csv") == slurp(campaign_csv));

  // The library on a site written here: short_study.hpp's soil and receivers.
  const auto forces = io::read_ground_forces(forces_csv);
  const propagation::Site site{{soil::Layer{0, 300e6, 0.3, 2000, 0.03}}, {}, 0.6, sleepers / 2, {8.0, 16.0, 32.0}};
  const propagation::FreeFieldModel model(site, forces.sleeper, forces.time_s.size(), forces.dt_s(), {.f_max_hz = 80, .impulse_s = 1});
  const auto lib = model.velocity(forces);
  const auto table = io::read_csv(campaign_csv);
  REQUIRE(lib.velocity_m_s.size() == 3);
  std::size_t differing = 0;
  for (std::size_t j = 0; j < 3; ++j) {
    const auto& column = table.column(j == 0 ? "receiver_8m" : j == 1 ? "receiver_16m" : "receiver_32m");
    REQUIRE(column.size() == lib.velocity_m_s[j].size());
    for (std::size_t i = 0; i < column.size(); ++i) differing += same_bits(column[i], lib.velocity_m_s[j][i]) ? 0 : 1;
  }
  CHECK(differing == 0);
  // And the origin matters: a sleeper off changes the bits.
  propagation::Site shifted = site;
  shifted.central_sleeper = sleepers / 2 - 1;
  const auto other = propagation::FreeFieldModel(shifted, forces.sleeper, forces.time_s.size(), forces.dt_s(),
                                                 {.f_max_hz = 80, .impulse_s = 1})
                         .velocity(forces);
  CHECK(other.velocity_m_s[0] != lib.velocity_m_s[0]);
}

}  // namespace

TEST_CASE("The campaign's ground velocity is the freefield command's and the library's, even sleeper count",
          "[fast][study][campaign][free-field]") {
  check_campaign_site(60);
}

TEST_CASE("The campaign's ground velocity is the freefield command's and the library's, odd sleeper count",
          "[slow][study][campaign][free-field]") {
  check_campaign_site(61);
}
