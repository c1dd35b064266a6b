// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Study → library objects, the one derivation every caller uses (the CLI,
// the campaign, Python, the benchmarks, the tests): the coupled problem of
// [track], [foundation], [vehicle], [irregularity] and [simulation] (paper
// §5, coupled/problem.hpp) and the free-field site of [soil] and [track]
// (paper §6, soil/free_field.hpp). Errors are reported at the study's keys.
#include <railvib/coupled/simulation.hpp>
#include <railvib/irregularity/irregularity_config.hpp>
#include <railvib/soil/free_field.hpp>

namespace railvib {
struct Study;
}

namespace railvib::study {

/// The models of the study's problem, without a rail profile: the [track]
/// on its [foundation] (the plugin made now), the [vehicle] built at its
/// speed, its Hertz constant, and the [irregularity]'s taper and wheel flats
/// (their wheel radius the vehicle's). Checked (Problem::validate and the
/// [simulation] options against it). A campaign builds these once per
/// configuration and varies only the rail sample (rail_profile_of).
[[nodiscard]] coupled::Problem problem_models_of(const Study& study);

/// The profile of `irregularity` over what the wheels of `problem` roll on
/// with `options` (coupled::profile_range); smooth for no irregularity.
/// `read_measured` reads a measured profile (default measured_profile()).
[[nodiscard]] irregularity::RailProfile rail_profile_of(const coupled::Problem& problem,
                                                        const irregularity::IrregularityConfig* irregularity,
                                                        const coupled::Options& options,
                                                        const irregularity::MeasuredProfileReader& read_measured = {});

/// problem_models_of() with the [irregularity] profile over the passage of
/// the [simulation] options: the problem `railvib simulate` runs.
[[nodiscard]] coupled::Problem problem_of(const Study& study);

/// The free-field site of the study: the [soil] layers and receivers, the
/// sleeper footprint (Study::free_field_footprint), the [track] spacing and
/// its central sleeper. InputError at soil.receivers when there are none.
[[nodiscard]] propagation::Site site_of(const Study& study);

}  // namespace railvib::study
