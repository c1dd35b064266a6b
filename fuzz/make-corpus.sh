#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Seeds the fuzz corpus: fuzz/make-corpus.sh DIR fills DIR/{study,composition,csv,campaign,npz}
# with the study and composition files of examples/ (a study file, campaign or
# plain, also seeds campaign), the hand-written seeds of
# fuzz/seeds/ and the kept crashing inputs of fuzz/regressions/. Only copies
# small files (libFuzzer's own -max_len bounds the inputs it makes).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:?usage: fuzz/make-corpus.sh DIR}
mkdir -p "$out"/{study,composition,csv,campaign,npz}
copy() {  # copy FILE TARGET: named after its path so that examples do not collide
  local name
  name=$(realpath --relative-to="$root" "$1" | tr '/' '_')
  [ "$(stat -c %s "$1")" -le 65536 ] && cp "$1" "$out/$2/$name"
  return 0
}
for f in "$root"/examples/*/*.toml; do
  if grep -q '^\[\[bogie_types\]\]' "$f"; then copy "$f" composition; else copy "$f" study; copy "$f" campaign; fi
done
for target in study composition csv campaign npz; do
  for f in "$root"/fuzz/seeds/$target/* "$root"/fuzz/regressions/$target/*; do
    [ -f "$f" ] && copy "$f" "$target"
  done
done
echo "corpus: $(ls "$out/study" | wc -l) study, $(ls "$out/composition" | wc -l) composition, $(ls "$out/csv" | wc -l) csv, $(ls "$out/campaign" | wc -l) campaign, $(ls "$out/npz" | wc -l) npz seeds in $out"
