// SPDX-License-Identifier: BSD-3-Clause
// The decoupling check of `railvib study` (campaign/hypothesis.hpp): v/c_R
// against the Rayleigh speed in closed form, the coupled route against the
// moving-load command's own synthesis, the hypothesis holding on the stiff
// Mévergnies site (Kouroussis et al. 2013 §7.2.3) and failing, with a
// warning, on the soft Ledsgård-like example near its peat layer's Rayleigh
// speed (141 km/h), where the track–soil interaction checks the growth of
// the ground's response (measured 33 % at 160 km/h; 6 % at 200 km/h and
// below 3 % at 100 km/h: the hypothesis fails in a band of speeds).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <vector>

#include <railvib/campaign/hypothesis.hpp>
#include <railvib/study/moving_load_study.hpp>

#include "support/cli_runner.hpp"

namespace {

const std::filesystem::path kSource = RAILVIB_SOURCE_DIR;

}  // namespace

using namespace railvib;

TEST_CASE("decoupling check on Mevergnies: v/c_R of the top layer, and the two routes agree (stiff soil)", "[fast][study_campaign]") {
  const Study study = load_study(kSource / "examples/thalys-mevergnies/C.toml");
  const auto c = campaign::check_decoupling(study);
  // Top layer E 129 MPa, nu 0.3, rho 1600: c_S = 176.0 m/s; Viktorov's
  // c_R = c_S (0.862 + 1.14 nu) / (1 + nu) = 163.2 m/s, an approximation
  // within 0.5 % of the Rayleigh equation's root for 0.25 <= nu <= 0.5.
  const double cs = std::sqrt(129e6 / (2 * 1.3) / 1600);
  const double viktorov = cs * (0.862 + 1.14 * 0.3) / 1.3;
  CHECK(c.rayleigh_speed_m_s == Approx(viktorov).epsilon(0.005));
  CHECK(c.speed_ratio() == Approx(300 / 3.6 / viktorov).epsilon(0.005));
  REQUIRE(c.receivers_m.size() == 5);
  // The paper's hypothesis: at v/c_R ~ 0.5 on this soil the coupling changes
  // the quasi-static free field by less than the 10 % the check warns at.
  CHECK(c.max_difference_percent < 10);
}

TEST_CASE("decoupling check: its coupled PPV is the moving-load passage's (same grid, same low-pass)", "[fast][study_campaign]") {
  const Study study = load_study(kSource / "examples/thalys-mevergnies/C.toml");
  campaign::HypothesisOptions o;
  o.f_max_hz = 60;
  const auto c = campaign::check_decoupling(study, o);
  auto setup = propagation::moving_load_setup(study);
  setup.options.f_max_hz = o.f_max_hz;
  const auto r = propagation::moving_load_response(setup.model, setup.axles, setup.options);
  for (std::size_t j = 0; j < c.receivers_m.size(); ++j) {
    const double ppv = *std::max_element(r.ground_velocity_m_s[j].begin(), r.ground_velocity_m_s[j].end(),
                                         [](double a, double b) { return std::abs(a) < std::abs(b); });
    // Two syntheses of one spectrum on the same grid, skipping the same k:
    // round-off of two FFT sums, 1e-9.
    CHECK(c.ppv_coupled_m_s[j] == Approx(std::abs(ppv)).epsilon(1e-9));
  }
}

TEST_CASE("decoupling check on the soft example site at 160 km/h: outside the hypothesis, with a warning in the report row", "[slow][study_campaign]") {
  const Study study = load_study(kSource / "examples/soft-soil-critical-speed/soft.toml", {"vehicle.speed_kmh=160"});
  campaign::Plan plan;
  plan.configurations.resize(1);
  plan.configurations[0].name = "soft";
  std::map<std::size_t, Study> studies;
  studies.emplace(0, study);
  std::ostringstream md;
  std::vector<std::string> warnings;
  campaign::decoupling_rows(md, plan, studies, [&](const std::string& w) { warnings.push_back(w); });
  INFO(md.str());
  REQUIRE(warnings.size() == 1);
  CHECK(warnings[0].find("soft") == 0);
  CHECK(md.str().find("**warning") != std::string::npos);
  CHECK(md.str().rfind("| decoupling hypothesis (soft)", 0) == 0);
  // v/c_R against the crust's (top layer's) Rayleigh speed: c_S = 72 m/s,
  // nu 0.489, Viktorov c_R = 68.6 m/s (within 0.5 %).
  CHECK(md.str().find("v/c_R = 0.647") != std::string::npos);
}

TEST_CASE("decoupling check: a study it cannot check gets a row saying why, and no warning", "[fast][study_campaign]") {
  campaign::Plan plan;
  plan.configurations.resize(1);
  plan.configurations[0].name = "C";
  std::map<std::size_t, Study> studies;
  studies.emplace(0, load_study(kSource / "examples/thalys-mevergnies/C.toml", {"soil.receivers=[]"}));
  std::ostringstream md;
  int warnings = 0;
  campaign::decoupling_rows(md, plan, studies, [&](const std::string&) { ++warnings; });
  CHECK(warnings == 0);
  CHECK(md.str().find("not checked: ") != std::string::npos);
  CHECK(md.str().find("soil.receivers") != std::string::npos);
}

TEST_CASE("decoupling rows: configurations with the same 2.5-D model share one check, with the rows each would get alone", "[slow][study_campaign]") {
  // A, B and C differ in [foundation] and the vehicle model, which the 2.5-D
  // check does not read beside a [soil]; a fourth at 250 km/h must get its own.
  campaign::Plan plan;
  std::map<std::size_t, Study> studies;
  const std::vector<std::pair<std::string, std::vector<std::string>>> configs = {
      {"A", {}}, {"B", {}}, {"C", {}}, {"C", {"vehicle.speed_kmh=250"}}};
  for (std::size_t i = 0; i < configs.size(); ++i) {
    plan.configurations.emplace_back().name = configs[i].first + std::to_string(i);
    studies.emplace(i, load_study(kSource / ("examples/thalys-mevergnies/" + configs[i].first + ".toml"), configs[i].second));
  }
  std::ostringstream together;
  campaign::decoupling_rows(together, plan, studies, {});
  std::string alone;
  for (const auto& [i, s] : studies) {
    std::map<std::size_t, Study> one;
    one.emplace(i, s);
    std::ostringstream md;
    campaign::decoupling_rows(md, plan, one, {});
    alone += md.str();
  }
  CHECK(together.str() == alone);
  // And the fourth row is another check: its speed ratio differs.
  CHECK(alone.find("v/c_R = 0.5103") != std::string::npos);
  CHECK(alone.find("(250 /") != std::string::npos);
}

TEST_CASE("decoupling check: kept in a cache folder and read back to the bit, for the same inputs only", "[fast][study_campaign]") {
  // The report's check costs a tenth of a 10-seed study: a warm run reads it.
  testing::ScratchDir dir("decoupling-cache");
  const Study study = load_study(kSource / "examples/thalys-mevergnies/C.toml");
  campaign::HypothesisOptions o;
  o.f_max_hz = 40;  // a cheap grid; the cache does not care
  o.cache_dir = dir.path / "cache";
  const auto computed = campaign::check_decoupling(study, o);
  CHECK_FALSE(computed.from_cache);
  auto files = [&] {
    std::vector<std::filesystem::path> f;
    for (const auto& e : std::filesystem::directory_iterator(o.cache_dir)) f.push_back(e.path());
    return f;
  };
  REQUIRE(files().size() == 1);
  const auto read = campaign::check_decoupling(study, o);
  CHECK(read.from_cache);
  // Every number the same double (hexadecimal floating point in the file).
  CHECK(read.speed_m_s == computed.speed_m_s);
  CHECK(read.rayleigh_speed_m_s == computed.rayleigh_speed_m_s);
  CHECK(read.max_difference_percent == computed.max_difference_percent);
  CHECK(read.receivers_m == computed.receivers_m);
  CHECK(read.ppv_coupled_m_s == computed.ppv_coupled_m_s);
  CHECK(read.ppv_decoupled_m_s == computed.ppv_decoupled_m_s);
  // Another input (the speed, the band) is another check, in a file of its own.
  const Study faster = load_study(kSource / "examples/thalys-mevergnies/C.toml", {"vehicle.speed_kmh=320"});
  const auto other = campaign::check_decoupling(faster, o);
  CHECK_FALSE(other.from_cache);
  CHECK(other.speed_m_s != computed.speed_m_s);
  o.f_max_hz = 30;
  CHECK_FALSE(campaign::check_decoupling(study, o).from_cache);
  CHECK(files().size() == 3);
  // A damaged file (cut short) is not used: the check is computed again,
  // with the same numbers, and the file made whole.
  o.f_max_hz = 40;
  for (const auto& f : files()) std::filesystem::resize_file(f, std::filesystem::file_size(f) - 5);
  const auto again = campaign::check_decoupling(study, o);
  CHECK_FALSE(again.from_cache);
  CHECK(again.ppv_coupled_m_s == computed.ppv_coupled_m_s);
  CHECK(campaign::check_decoupling(study, o).from_cache);
}
