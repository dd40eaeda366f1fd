#!/bin/bash
# Generates the training data of the committed LDTrack `small` weights (MODEL_CARD.md, "Data"):
# the suite data, the default corridor and the crowd-weighting seeds; finished parts are skipped,
# so an interrupted run continues where it stopped. train_small.sh calls it first.
# Usage: tracker/ldtrack/weights/training_data.sh DATA   (about 1.5 GB, ~15 min on one core)
#   then pass DATA/suite/*/seed-*, DATA/corridor/seed-* and DATA/crowd/*/seed-* to --data
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$here/../../..
ldtrack=${LDTRACK_BIN:-$root/build/ldtrack}
data=${1:?usage: $0 DATA}
# 1. the suite data of the previous stages: 14 scenarios x 2 training seeds x 120 frames
LDTRACK_BIN=$ldtrack "$root/scenarios/suite/generate_training_data.sh" "$data/suite" 120 2
# 2. the default corridor, seeds 101-106, 300 frames
for s in 101 102 103 104 105 106; do
  d=$data/corridor/seed-$s
  [ -f "$d/.done" ] || { "$ldtrack" generate "$root/scenarios/suite/default.yaml" --seed $s --frames 300 -o "$d" --force -q && touch "$d/.done"; }
done
# 3. crowd weighting: the remaining training seeds (3rd on) of the crowd and pose scenes, 240 frames
for name in rcpc1_guide_corridor rcpc2_conference_crowd rcpc3_poster_room iod_hallway_groups \
            isrt_campus_poses focus_pose_change focus_similar_clothing; do
  f=$root/scenarios/suite/$name.yaml
  n=0
  for seed in $(sed -n 's/^train_seeds: *\[\(.*\)\].*/\1/p' "$f" | tr -d ' ' | tr ',' ' '); do
    n=$((n + 1)); [ "$n" -ge 3 ] || continue
    d=$data/crowd/$name/seed-$seed
    [ -f "$d/.done" ] || { "$ldtrack" generate "$f" --seed "$seed" --frames 240 -o "$d" --force -q && touch "$d/.done"; }
  done
done
