#!/bin/bash
# Paper's Table 1 on this suite: every suite scenario at its first test seed, LDTrack against SORT,
# DeepSORT and ByteTrack fed by the LDTrack detector, and the baselines fed by the sim detector.
# Usage: scenarios/suite/compare_on_test_seeds.sh OUT [FRAMES] [SCENARIO.yaml...]
#   OUT/<scenario>/ldtrack_detector/ and OUT/<scenario>/sim_detector/: `ldtrack run` outputs
#   (report.md, report.json). FRAMES (default 120) caps each scenario's length.
# Set LDTRACK_WEIGHTS to try other LDTrack weights (default: the committed ones).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
ldtrack=${LDTRACK_BIN:-$here/../../build/ldtrack}
out=${1:?usage: $0 OUT [FRAMES] [SCENARIO.yaml...]}
frames=${2:-120}
shift $(( $# >= 2 ? 2 : 1 ))
scenarios=("$@")
[ ${#scenarios[@]} -gt 0 ] || scenarios=("$here"/*.yaml)
config=()
if [ -n "${LDTRACK_WEIGHTS:-}" ]; then
  mkdir -p "$out"
  printf "ldtrack:\n  weights: %s\n" "$LDTRACK_WEIGHTS" > "$out/weights.yaml"
  config=(--config "$out/weights.yaml")
fi
for f in "${scenarios[@]}"; do
  name=$(basename "$f" .yaml)
  seed=$(sed -n 's/^test_seeds: *\[ *\([0-9]*\).*/\1/p' "$f")
  if [ -z "$seed" ]; then echo "skip $name: no test_seeds"; continue; fi
  echo "== $name (test seed $seed, $frames frames)"
  "$ldtrack" run "$f" --seed "$seed" --frames "$frames" --tracker ldtrack,sort,deepsort,bytetrack \
    --detector ldtrack --no-video -q --force "${config[@]}" -o "$out/$name/ldtrack_detector"
  "$ldtrack" run "$f" --seed "$seed" --frames "$frames" --tracker sort,deepsort,bytetrack \
    --detector sim --no-video -q --force -o "$out/$name/sim_detector"
done
