// SPDX-License-Identifier: BSD-3-Clause
#include <railvib/study/simulation.hpp>

#include <railvib/study/builders.hpp>
#include <railvib/study/study.hpp>

#include "run_keys.hpp"

namespace railvib::study {

namespace {

// The run of `problem` through `run` with the study's integrator and
// options (errors reported at the study's keys).
template <class Run>
auto run_study_simulation(const Study& study, const coupled::Problem& problem, Run&& run) {
  const SimulationConfig& sc = study.require_simulation();
  const auto integrator = study.plugin_loader().make_integrator(sc.integrator, sc.integrator_parameters);
  decltype(run(problem, *integrator, sc.options)) r;
  detail::validated(study.document->root(), detail::run_keys(), [&] { r = run(problem, *integrator, sc.options); });
  return r;
}

coupled::SimulationResult keep_all(const coupled::Problem& p, Integrator& i, const coupled::Options& o) {
  return coupled::simulate(p, i, o);
}

}  // namespace

coupled::SimulationResult simulate(const Study& study) { return run_study_simulation(study, problem_of(study), keep_all); }

coupled::SimulationResult simulate(const Study& study, const coupled::Problem& problem) {
  return run_study_simulation(study, problem, keep_all);
}

coupled::RunSummary simulate(const Study& study, coupled::Observer& observer) {
  return run_study_simulation(study, problem_of(study), [&](const coupled::Problem& p, Integrator& i, const coupled::Options& o) {
    return coupled::simulate(p, i, o, observer);
  });
}

}  // namespace railvib::study
