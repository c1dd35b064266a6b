#pragma once
// A coupled run as a study asks for it ([track], [foundation], [vehicle],
// [simulation], optional [irregularity]): the study's plugins and sections
// turned into the library's simulation (coupled/simulation.hpp).
#include <railvib/coupled/simulation.hpp>

namespace railvib {
struct Study;
}

namespace railvib::coupled {

/// Builds the coupled system of a study and runs it.
[[nodiscard]] SimulationResult simulate(const Study& study);

}  // namespace railvib::coupled
