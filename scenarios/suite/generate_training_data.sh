#!/bin/bash
# Training data for `ldtrack train`, as used for the committed LDTrack weights: the first SEEDS
# training seeds of every suite scenario, FRAMES frames each, all of the scenario's cameras.
# Usage: scenarios/suite/generate_training_data.sh OUT [FRAMES=120] [SEEDS=2]
#   OUT/<scenario>/seed-<seed>/<scenario>-<camera>/  (pass each seed folder to --data)
# Finished seeds are skipped, so an interrupted run continues where it stopped.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
ldtrack=${LDTRACK_BIN:-$here/../../build/ldtrack}
out=${1:?usage: $0 OUT [FRAMES] [SEEDS]}
frames=${2:-120}
per_scenario=${3:-2}
for f in "$here"/*.yaml; do
  name=$(basename "$f" .yaml)
  seeds=$(sed -n 's/^train_seeds: *\[\(.*\)\].*/\1/p' "$f" | tr -d ' ' | tr ',' ' ')
  [ -n "$seeds" ] || continue
  n=0
  for seed in $seeds; do
    n=$((n + 1))
    [ "$n" -le "$per_scenario" ] || break
    dir="$out/$name/seed-$seed"
    [ -f "$dir/.done" ] && continue
    "$ldtrack" generate "$f" --seed "$seed" --frames "$frames" -o "$dir" --force -q
    touch "$dir/.done"
  done
done
