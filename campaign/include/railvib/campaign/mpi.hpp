#pragma once
// `mpirun -np N railvib study …` (docs/mpi.md): the cases of a campaign
// shared among MPI ranks with dynamic load balancing. Every MPI call of
// railvib is in campaign/mpi/ (built when RAILVIB_WITH_MPI is ON); the rest
// of the library sees only this header and the CaseDistributor interface.
//
// Protocol (MPI_COMM_WORLD, MPI_THREAD_FUNNELED): rank 0's main thread is a
// dispatcher that polls (MPI_Iprobe, then a 1 ms sleep when idle) for a
// worker's message "record of the case I finished (none the first time),
// give me another" and answers with the next case of the list or "stop";
// rank 0's second thread computes cases from the same list, without MPI.
// So rank 0 computes too, a worker waits one round trip per case, and the
// root holds one record per case (the time series only of the cases the
// report draws). A worker's request and grant are blocking calls (rank 0
// answers within its ~1 ms polling interval); the barriers, where a rank may
// wait for a whole case, sleep in MPI_Test loops rather than spin a core.
#include <memory>

#include <railvib/campaign/run.hpp>

namespace railvib::campaign::mpi {

/// Whether this build has MPI (RAILVIB_WITH_MPI).
[[nodiscard]] bool built() noexcept;

/// Whether this process was started by an MPI launcher (mpirun, srun):
/// OMPI_COMM_WORLD_SIZE, PMIX_RANK or PMI_RANK is set.
[[nodiscard]] bool launched() noexcept;

/// Initialises MPI (finalised when the object goes) and shares cases among
/// the ranks of MPI_COMM_WORLD; nullptr when the build has no MPI or the
/// process was not launched by MPI.
[[nodiscard]] std::unique_ptr<CaseDistributor> start(int& argc, char**& argv);

/// Ends every rank of the job (MPI_Abort) with `code`; without MPI, exit(code).
[[noreturn]] void abort(int code);

}  // namespace railvib::campaign::mpi
