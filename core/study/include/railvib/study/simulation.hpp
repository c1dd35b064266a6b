// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A coupled run as a study asks for it ([track], [foundation], [vehicle],
// [simulation], optional [irregularity]): the study's plugins and sections
// turned into the library's simulation (coupled/simulation.hpp), through
// the builders of study/builders.hpp.
#include <railvib/coupled/simulation.hpp>

namespace railvib {
struct Study;
}

namespace railvib::study {

/// Builds the coupled problem of a study (study::problem_of) and runs it.
[[nodiscard]] coupled::SimulationResult simulate(const Study& study);
/// Runs `problem` (built from `study`, e.g. by problem_models_of() once and
/// given its rail sample) with the study's [simulation] integrator and options.
[[nodiscard]] coupled::SimulationResult simulate(const Study& study, const coupled::Problem& problem);
/// The same, handing every sample to `observer` (which may throw to stop the run).
coupled::RunSummary simulate(const Study& study, coupled::Observer& observer);

}  // namespace railvib::study

namespace railvib::coupled {

// The former names of study::simulate (the study layer's, not the physics'),
// kept so that callers written against them still compile.
[[nodiscard]] inline SimulationResult simulate(const Study& s) { return study::simulate(s); }
inline RunSummary simulate(const Study& s, Observer& observer) { return study::simulate(s, observer); }

}  // namespace railvib::coupled
