#!/usr/bin/env bash
# MPI throughput of `railvib study` (docs/benchmarks.md, docs/mpi.md): the
# same sweep serial on one thread, under mpirun on 1 and on 2 ranks, and the
# per-case cost of the MPI layer (RAILVIB_MPI_STATS: each worker's time in
# MPI, rank 0's time serving the workers' records).
#   benchmarks/mpi_throughput.sh [BUILD_DIR] [SEEDS]
# Default: examples/cluster/sweep.toml with 2 seeds (2 × 4 × 2 = 16 runs).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
seeds=${2:-2}
railvib=$build/bin/railvib
study=$root/examples/cluster/sweep.toml
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export RAILVIB_CACHE_DIR=$work/cache OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
common=(study "$study" --seeds "$seeds" --threads 1 --no-plot --quiet)
now() { date +%s.%N; }

echo "machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(nproc) cores"
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"
"$railvib" "${common[@]}" -o "$work/warm" >/dev/null  # fills the soil cache: every run below reads it
runs=$(($(wc -l <"$work/warm/summary.csv") - 1))
echo "runs: $runs (cache warm)"

t0=$(now); "$railvib" "${common[@]}" -o "$work/serial" >/dev/null; t1=$(now)
serial=$(echo "$t1 - $t0" | bc -l)
t0=$(now); mpirun -np 1 "$railvib" "${common[@]}" -o "$work/np1" >/dev/null; t1=$(now)
np1=$(echo "$t1 - $t0" | bc -l)
t0=$(now); RAILVIB_MPI_STATS=1 mpirun -np 2 "$railvib" "${common[@]}" -o "$work/np2" >/dev/null 2>"$work/np2.err"; t1=$(now)
np2=$(echo "$t1 - $t0" | bc -l)
for d in np1 np2; do cmp -s "$work/serial/summary.csv" "$work/$d/summary.csv" || echo "WARNING: $d summary.csv differs from the serial run"; done

printf 'serial, 1 thread : %6.2f s wall, %.3f s per run\n' "$serial" "$(echo "$serial / $runs" | bc -l)"
printf 'mpirun -np 1     : %6.2f s wall\n' "$np1"
printf 'mpirun -np 2     : %6.2f s wall, throughput x%.2f of -np 1, x%.2f of serial\n' "$np2" \
  "$(echo "$np1 / $np2" | bc -l)" "$(echo "$serial / $np2" | bc -l)"
grep 'railvib mpi' "$work/np2.err" || true
# Rank 0's computing per case beside its dispatcher: a campaign of equal
# cases (C.toml, 4 × SEEDS samples and the smooth run), -np 1 (no
# dispatcher: the serial path) against each rank of -np 2, in thread CPU
# seconds (which the machine's other jobs inflate less than wall time).
equal=(study "$root/examples/thalys-mevergnies/C.toml" --threads 1 --no-plot --quiet)
"$railvib" "${equal[@]}" --seeds 1 -o "$work/warm-c" >/dev/null
equal+=(--seeds $((4 * seeds)))
for n in 1 2; do
  RAILVIB_MPI_STATS=1 mpirun -np $n "$railvib" "${equal[@]}" -o "$work/equal$n" >/dev/null 2>"$work/equal$n.err"
  sed -n 's/.*rank \([0-9]*\): \([0-9]*\) cases, \([0-9.]*\) s computing (\([0-9.]*\) s CPU).*/\1 \2 \3 \4/p' "$work/equal$n.err" |
    while read -r rank k s c; do
      printf 'equal cases, -np %s, rank %s: %2s cases, %.4f s wall, %.4f s CPU per case\n' "$n" "$rank" "$k" "$(echo "$s / $k" | bc -l)" \
        "$(echo "$c / $k" | bc -l)"
    done
  grep -h 'railvib mpi' "$work/equal$n.err" || true
done
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
