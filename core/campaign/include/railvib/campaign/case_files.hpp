// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Forwarding header: the files of one run are written by the run-output
// module, <railvib/io/run_output.hpp> (time series, CSV or .npz) and
// <railvib/analysis/receiver_metrics.hpp> (metrics.csv, attenuation.csv).
// These names stay for code written against campaign::.
#include <railvib/analysis/receiver_metrics.hpp>
#include <railvib/io/run_output.hpp>

namespace railvib::campaign {

using analysis::write_attenuation;
using analysis::write_receiver_metrics;
using io::receiver_column;
using io::write_ground_velocity;
using io::write_receptance;
using io::write_time_table;

}  // namespace railvib::campaign
