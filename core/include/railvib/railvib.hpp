// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// railvib for a research code, in one include (link railvib::railvib):
// the common path from a study file or from plain structs to the ground
// vibration at a receiver. Layers, bottom to top (docs/using-cpp.md):
//   plugin SDK (Foundation, Integrator, PluginContext) and core basics
//   → physics: track, vehicle (multibody), irregularity, soil, coupled
//   → propagation (free field) and analysis (metrics, spectra)
//   → study (TOML study files, the chain a study asks for).
// Every header can also be included on its own.
#include <railvib/core/error.hpp>
#include <railvib/version.hpp>

// Plugins: the host that loads foundations and integrators.
#include <railvib/host/plugin_loader.hpp>
#include <railvib/foundations/parameters.hpp>
#include <railvib/integrators/parameters.hpp>

// The track and its receptance.
#include <railvib/track/receptance.hpp>
#include <railvib/track/track_config.hpp>
#include <railvib/track/track_model.hpp>

// The vehicle: compositions (the Thalys preset), models A and C, the rigid track.
#include <railvib/vehicle/composition.hpp>
#include <railvib/vehicle/rigid_track.hpp>
#include <railvib/vehicle/vehicle_config.hpp>
#include <railvib/vehicle/vehicle_model.hpp>

// The rail profile.
#include <railvib/irregularity/irregularity_config.hpp>
#include <railvib/irregularity/rail_profile.hpp>

// The coupled run: Problem, Options, Observer, simulate().
#include <railvib/coupled/simulation.hpp>

// The soil, the ground forces and the free field.
#include <railvib/soil/free_field.hpp>
#include <railvib/soil/ground_forces.hpp>
#include <railvib/soil/layer.hpp>
#include <railvib/soil/soil_config.hpp>

// Signal analysis of the results.
#include <railvib/analysis/attenuation.hpp>
#include <railvib/analysis/din4150.hpp>
#include <railvib/analysis/spectrum.hpp>
#include <railvib/analysis/third_octave.hpp>
#include <railvib/analysis/receiver_metrics.hpp>
#include <railvib/analysis/vibration_metrics.hpp>

// The files of a run (CSV or .npz time series) and reading them back.
#include <railvib/io/run_output.hpp>

// Study files and what they run.
#include <railvib/study/simulation.hpp>
#include <railvib/study/study.hpp>
