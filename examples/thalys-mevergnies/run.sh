#!/usr/bin/env bash
# The Thalys HST at 300 km/h at Mévergnies (Kouroussis, Verlinden & Conti
# 2013, §7), configurations A, B and C: installs the dependencies, builds
# railvib, then for each configuration
#   1. simulates the vehicle/track system (ground and contact forces),
#   2. propagates the ground forces through the layered soil to the
#      receivers at 9–25 m (ground velocity, PPV, KB_Fmax, attenuation fit),
# and finally compares the three configurations' ground force under the
# central sleeper (paper Figs. 13–14) and analyses the 9 m ground velocity of
# C (Figs. 15–17) and its attenuation with distance (Fig. 18).
# Output: out/thalys-mevergnies/ (see README.md in this folder).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${RAILVIB_BUILD_DIR:-$root/build}
out=${1:-$root/out/thalys-mevergnies}
"$root/scripts/install-deps.sh"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j"$(nproc)" --target railvib railvib_builtin_plugins
rv="$build/bin/railvib"
for c in A B C; do
  "$rv" simulate "$here/$c.toml" -o "$out/$c/simulation"
  "$rv" freefield "$here/$c.toml" --forces "$out/$c/simulation/ground_forces.csv" -o "$out/$c/freefield"
done
central=sleeper_80
mkdir -p "$out/forces"
for c in A B C; do ln -sf "$out/$c/simulation/ground_forces.csv" "$out/forces/ground_forces_$c.csv"; done
"$rv" analyze "$out/forces/ground_forces_A.csv" --column "$central" --unit N --band-min 2 \
  --compare "$out/forces/ground_forces_B.csv:$central" \
  --compare "$out/forces/ground_forces_C.csv:$central" -o "$out/compare-ground-force"
"$rv" analyze "$out/C/freefield/ground_velocity.csv" --column receiver_9m --band-min 2 -o "$out/C/ground-velocity-9m"
"$rv" analyze "$out/C/freefield/ground_velocity.csv" \
  --columns receiver_9m,receiver_15m,receiver_18m,receiver_23m,receiver_25m \
  --distances 9,15,18,23,25 --band-min 2 -o "$out/C/attenuation"
echo "results: $out"
