#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Builds the libFuzzer targets of the readers in build-fuzz/ (clang-16, ASan +
# UBSan) and runs one (docs/fuzzing.md):
#   scripts/fuzz.sh TARGET [SECONDS]     TARGET: study, composition, csv, campaign or npz; default 600 s
# One job, one worker, nice 10 (the machine is shared). The corpus grows in
# build-fuzz/corpus/TARGET (seeded by fuzz/make-corpus.sh); a crashing input
# lands in build-fuzz/findings/TARGET/ — keep it under fuzz/regressions/TARGET/
# with the fix. The last lines of libFuzzer's log (cov, ft, corp, exec/s) go
# to build-fuzz/logs/TARGET-<date>.log.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
target=${1:?usage: scripts/fuzz.sh study|composition|csv|campaign|npz [SECONDS]}
seconds=${2:-600}
case "$target" in study|composition|csv|campaign|npz) ;; *) echo "unknown target '$target' (study, composition, csv, campaign, npz)" >&2; exit 2 ;; esac
build=${RAILVIB_FUZZ_BUILD_DIR:-$root/build-fuzz}
cxx=${CXX_FUZZ:-clang++-16}
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER="$cxx" "${launcher[@]}" \
  -DRAILVIB_BUILD_FUZZERS=ON -DRAILVIB_BUILD_TESTS=OFF -DRAILVIB_BUILD_BENCHMARKS=OFF \
  -DRAILVIB_BUILD_EXAMPLES=OFF -DRAILVIB_BUILD_PYTHON=OFF >/dev/null
nice -n 10 cmake --build "$build" -j2 --target "fuzz_$target"
"$root/fuzz/make-corpus.sh" "$build/corpus"
mkdir -p "$build/findings/$target" "$build/logs"
log="$build/logs/$target-$(date -u +%Y%m%dT%H%M%SZ).log"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# -timeout=2: an input that takes over 1 s is a hang; -rss_limit_mb=2048: memory must stay bounded.
set +e
nice -n 10 "$build/bin/fuzz_$target" -max_total_time="$seconds" -timeout=2 -rss_limit_mb=2048 \
  -print_final_stats=1 -artifact_prefix="$build/findings/$target/" \
  "$build/corpus/$target" 2>&1 | tee "$log" | grep -E '^#[0-9]+[[:space:]]+(INITED|DONE)|ERROR|SUMMARY|stat::|Test unit written|artifact'
status=${PIPESTATUS[0]}
set -e
echo "log: $log (exit $status)"
exit "$status"
