#!/bin/bash
# Slurm batch script for a railvib campaign over MPI (docs/mpi.md).
#   sbatch examples/cluster/railvib-sweep.slurm            (from the repository)
#   sbatch --export=ALL,STUDY=my.toml,OUT=results railvib-sweep.slurm
# One MPI rank per core, one thread per rank: each rank runs whole cases
# (simulation, free field, analysis) one after the other, so ranks × threads
# must not exceed the cores Slurm gives the job.
#SBATCH --job-name=railvib-sweep
#SBATCH --nodes=2
#SBATCH --ntasks-per-node=32
#SBATCH --cpus-per-task=1
#SBATCH --time=01:00:00
#SBATCH --output=railvib-sweep-%j.log
set -euo pipefail

STUDY=${STUDY:-examples/cluster/sweep.toml}
OUT=${OUT:-results/sweep-${SLURM_JOB_ID}}
# The soil transfer functions, shared by every run on the same site: keep them
# on a shared file system so that each node reads what one rank built.
export RAILVIB_CACHE_DIR=${RAILVIB_CACHE_DIR:-$HOME/.cache/railvib}
export OMP_NUM_THREADS=1

# The runs already complete in $OUT (a job that hit its time limit, a node
# lost) are not run again: rerun this script with RESUME=1.
if [ "${RESUME:-0}" = 1 ]; then
  where=(--resume "$OUT")
else
  where=(-o "$OUT")
fi
# srun starts the ranks with Slurm's PMI; `mpirun` works as well inside the allocation.
srun --mpi=pmix railvib study "$STUDY" "${where[@]}" --threads "${SLURM_CPUS_PER_TASK:-1}" --quiet
