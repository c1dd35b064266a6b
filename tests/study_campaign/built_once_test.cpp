// SPDX-License-Identifier: BSD-3-Clause
// A campaign builds each configuration × sweep point's models once and
// varies only the rail sample (issue 22 step 4). Checked against the other
// route, every case built from scratch from its own study
// (Plan::case_study → study::simulate: parse, foundation, track, vehicle,
// profile): the files must be the same bytes. Also: a measured profile is
// read once for all the cases that roll on it, and each configuration's
// folder holds its effective study (issue 23).
#include <map>

#include <catch2/catch.hpp>

#include <railvib/campaign/case_files.hpp>
#include <railvib/campaign/run.hpp>
#include <railvib/irregularity/rail_profile.hpp>
#include <railvib/study/study.hpp>

#include "study_campaign/short_study.hpp"
#include "support/cli_runner.hpp"

namespace fs = std::filesystem;
using namespace railvib;
using namespace railvib::testing;

namespace {

campaign::RunOptions cheap_options() {
  campaign::RunOptions o;
  o.threads = 2;
  o.free_field.f_max_hz = 80;
  o.free_field.impulse_s = 1;
  return o;
}

// Every case of `plan` run alone from its own study, its force files
// written as the campaign writes them, compared byte for byte.
void check_cases_built_alone(const campaign::Plan& plan, const fs::path& out, const fs::path& scratch) {
  for (std::size_t i = 0; i < plan.cases.size(); ++i) {
    const auto& k = plan.cases[i];
    INFO("case " << k.folder);
    const coupled::SimulationResult r = study::simulate(plan.case_study(i));
    const fs::path mine = scratch / ("case_" + std::to_string(i));
    fs::create_directories(mine);
    campaign::write_time_table(mine / "contact_forces.csv", "wheelset_", r.time_s, r.contact_force_n);
    CHECK(slurp(mine / "contact_forces.csv") == slurp(out / k.folder / "contact_forces.csv"));
    if (fs::exists(out / k.folder / "ground_forces.csv")) {
      campaign::write_time_table(mine / "ground_forces.csv", "sleeper_", r.time_s, r.ground_force_n);
      CHECK(slurp(mine / "ground_forces.csv") == slurp(out / k.folder / "ground_forces.csv"));
    }
  }
}

}  // namespace

TEST_CASE("a campaign's cases on models built once per point are those of each case built alone, byte for byte", "[slow][study_campaign]") {
  ScratchDir dir("built-once");
  // Two foundations, two seeds and a smooth rail at two speeds: 12 cases on 4 points.
  const auto file = write_short_campaign(dir.path, "[sweep]\nvehicle.speed_kmh = [216, 180]\n");
  const campaign::Plan plan = campaign::read_plan(file);
  REQUIRE(plan.cases.size() == 12);
  const fs::path out = dir.path / "out";
  (void)campaign::run_plan(plan, out, cheap_options());
  check_cases_built_alone(plan, out, dir.path / "alone");
}

TEST_CASE("a measured profile is read once for every case that rolls on it, with the results of reading it per case", "[fast][study_campaign]") {
  ScratchDir dir("measured-once");
  {
    std::ofstream csv(dir.path / "profile.csv");
    csv << "x_m,h_m\n";
    for (int n = 0; n <= 400; ++n) csv << -20.0 + 0.25 * n << "," << 1e-4 * std::sin(0.7 * n) << "\n";
  }
  write_text(dir.path / "W.toml", short_study_toml(kWinkler));
  write_text(dir.path / "study.toml",
             "format = 1\nseeds = 3\nsmooth = false\n"
             "[[configuration]]\nname = \"W\"\nfile = \"W.toml\"\n"
             "set = [\"irregularity.kind=\\\"profile\\\"\", \"irregularity.file=\\\"profile.csv\\\"\", \"soil.receivers=[8.0]\"]\n"
             "[sweep]\nvehicle.speed_kmh = [216, 180, 144]\n");
  const campaign::Plan plan = campaign::read_plan(dir.path / "study.toml");
  REQUIRE(plan.cases.size() == 3);  // a measured rail has one sample: one case per speed
  std::map<fs::path, int> reads;
  std::mutex m;
  campaign::RunOptions o = cheap_options();
  o.read_measured_profile = [&](const fs::path& f) {
    std::lock_guard lock(m);
    ++reads[f];
    return irregularity::measured_profile(f);
  };
  const fs::path out = dir.path / "out";
  const auto result = campaign::run_plan(plan, out, o);
  CHECK(result.failed == 0);
  REQUIRE(reads.size() == 1);
  CHECK(reads.begin()->first.filename() == "profile.csv");
  CHECK(reads.begin()->second == 1);
  check_cases_built_alone(plan, out, dir.path / "alone");
}

TEST_CASE("each configuration's folder holds its effective study and the run's provenance", "[fast][study_campaign]") {
  ScratchDir dir("configuration-provenance");
  const auto file = write_short_campaign(dir.path, "[sweep]\nvehicle.speed_kmh = [216, 180]\n", 1);
  campaign::Plan plan = campaign::read_plan(file);
  // Only the smooth runs: the provenance is written with the receptances, before any case.
  plan.cases.erase(std::remove_if(plan.cases.begin(), plan.cases.end(), [](const campaign::Case& c) { return !c.sample.smooth; }),
                   plan.cases.end());
  const fs::path out = dir.path / "out";
  (void)campaign::run_plan(plan, out, cheap_options());
  for (const auto& [folder, model, speed] : {std::tuple{"W-speed_kmh_216", "winkler", 60.0}, std::tuple{"K-speed_kmh_180", "clm", 50.0}}) {
    INFO(folder);
    const fs::path f = out / folder / "study.toml";
    REQUIRE(fs::is_regular_file(f));
    // The study as it ran: the configuration's file with the sweep value applied.
    const Study st = parse_study(slurp(f), (dir.path / "again.toml").string());
    CHECK(st.foundation->model == model);
    CHECK(st.vehicle->speed_m_s == Approx(speed).epsilon(1e-15));
    CHECK(st.vehicle->composition.bogies.size() == 4);
    const std::string json = slurp(out / folder / "run.json");
    CHECK_THAT(json, Catch::Contains(std::string("vehicle.speed_kmh=") + (speed == 60.0 ? "216" : "180")));
    CHECK_THAT(json, Catch::Contains("\"sha256\""));
  }
}
