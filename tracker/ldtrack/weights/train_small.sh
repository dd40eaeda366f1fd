#!/bin/bash
# Reproduces the committed LDTrack `small` weights' last two stages (MODEL_CARD.md, "Stage 5" and
# "Stage 6"): generates the training data (finished parts are skipped), warm-starts from the
# stage-4 weights in git, adding a stride-8 feature level that the encoder reads without updating
# (stage 5: STEPS steps, learning rates x0.1 after DROP), then continues that run with the
# learning rates raised again (stage 6: to STEPS6 steps, x0.1 after DROP6).
# Usage: tracker/ldtrack/weights/train_small.sh DATA OUT [STEPS=14000] [DROP=10500]
#                                               [STEPS6=25000] [DROP6=21500]
#   DATA: folder for the generated sequences (about 1.5 GB); OUT: run folder (OUT/small.pt ...)
# One CPU thread; run the same command again to continue an interrupted run from OUT/small.ckpt.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$here/../../..
ldtrack=${LDTRACK_BIN:-$root/build/ldtrack}
data=${1:?usage: $0 DATA OUT [STEPS] [DROP]}
out=${2:?usage: $0 DATA OUT [STEPS] [DROP]}
steps=${3:-14000}
drop=${4:-10500}
steps6=${5:-25000}
drop6=${6:-21500}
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
# 4. training, warm-started from the weights committed before this stage (git history)
init=$out/init
if [ ! -f "$init/small.pt" ]; then
  mkdir -p "$init"
  git -C "$root" show 3765dc3:tracker/ldtrack/weights/small.pt > "$init/small.pt.tmp" && mv "$init/small.pt.tmp" "$init/small.pt"
  git -C "$root" show 3765dc3:tracker/ldtrack/weights/small.json > "$init/small.json"
fi
args=()
for d in "$data"/suite/*/seed-* "$data"/corridor/seed-* "$data"/crowd/*/seed-*; do args+=(--data "$d"); done
mkdir -p "$out"
common=(--profile small -o "$out/small.pt" --threads 1 --lr-backbone 1e-4 --log-every 20
        --checkpoint-every 250 --seed 5 --high-noise 0.5 --feature-levels 3 --encoded-levels 2)
# stage 5 (OUT/.stage5-done marks its end)
if [ ! -f "$out/.stage5-done" ]; then
  start=(--init-from "$init/small.pt")
  [ -f "$out/small.ckpt" ] && start=(--resume "$out/small.ckpt")  # continue an interrupted run
  OPENBLAS_NUM_THREADS=1 "$ldtrack" train "${args[@]}" "${common[@]}" --steps "$steps" --lr-drop "$drop" \
    "${start[@]}"
  touch "$out/.stage5-done"
fi
# stage 6: the same run continued, the learning rates back at 1e-4 until DROP6
OPENBLAS_NUM_THREADS=1 "$ldtrack" train "${args[@]}" "${common[@]}" --steps "$steps6" --lr-drop "$drop6" \
  --lr 1e-4 --resume "$out/small.ckpt"
