#!/bin/bash
# Reproduces the committed LDTrack `small` weights' last five stages (MODEL_CARD.md, "Stage 5",
# "Stage 6", "Stage 7", "Stage 9" and "Stage 10"): generates the training data (finished parts are
# skipped), warm-starts from the stage-4 weights in git, adding a stride-8 feature level that the
# encoder reads without updating (stage 5: STEPS steps, learning rates x0.1 after DROP), continues
# that run with the learning rates raised again (stage 6: to STEPS6 steps, x0.1 after DROP6), starts
# a new run from stage 6's weights with the centre-heatmap loss (stage 7: OUT/stage7/small.pt,
# 14,000 steps, x0.1 after 11,750), then a short new run from stage 7's weights with IoU-aware class
# targets (stage 9: OUT/stage9/small.pt, 3,250 steps, x0.1 after 2,500, written with the tuned
# tracking thresholds), then stage 10: stage 9's recipe continued for 2,000 steps with another
# sampling seed (OUT/stage10/run/small.pt, x0.1 after 1,500) and the element-wise mean of stage 9
# and that continuation (OUT/stage10/small.pt: the committed weights; its JSON gets the inference
# settings chosen on validation afterwards: the zoomed crop and detection support). Stage 8 was an
# experiment that did not pay.
# It reproduces the recipe, not the bytes: run again on 2026-12-25 (fresh data, that session's
# binary), stage 10's last run gave other weights, 0.029 validation MOTA below the committed ones
# (MODEL_CARD.md, "sixteenth session"). The float rounding of a training step differs between
# machines and between binaries from the first step on, and training amplifies it into another
# draw of the recipe ("seventeenth session"); the committed weights are one draw, and the inference
# settings chosen on them since fit them better than other draws.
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
# 1-3. the training data (training_data.sh: finished parts are skipped)
LDTRACK_BIN=$ldtrack "$here/training_data.sh" "$data"
# 4. training, warm-started from the weights committed before this stage (git history)
init=$out/init
if [ ! -f "$init/small.pt" ]; then
  mkdir -p "$init"
  git -C "$root" show 3765dc3:tracker/ldtrack/weights/small.pt > "$init/small.pt.tmp" && mv "$init/small.pt.tmp" "$init/small.pt"
  git -C "$root" show 3765dc3:tracker/ldtrack/weights/small.json > "$init/small.json"
fi
args=()
for d in "$data"/suite/*/seed-* "$data"/corridor/seed-* "$data"/crowd/*/seed-*; do args+=(--data "$d"); done
# the options every stage since 5 shares (one thread, the stride-8 level the encoder reads only)
shared=(--profile small --threads 1 --lr-backbone 1e-4 --log-every 20 --checkpoint-every 250
        --high-noise 0.5 --feature-levels 3 --encoded-levels 2)
# train_run DIR INIT ARGS...: a run writing DIR/small.pt, warm-started from the weights INIT, or
# continued from DIR/small.ckpt when an interrupted run left one; ARGS are the stage's own options
train_run() {
  local dir=$1 init=$2
  shift 2
  mkdir -p "$dir"
  local start=(--init-from "$init")
  [ -f "$dir/small.ckpt" ] && start=(--resume "$dir/small.ckpt")
  OPENBLAS_NUM_THREADS=1 "$ldtrack" train "${args[@]}" "${shared[@]}" -o "$dir/small.pt" "$@" "${start[@]}"
}
# stage 5 (OUT/.stage5-done marks its end)
if [ ! -f "$out/.stage5-done" ]; then
  train_run "$out" "$init/small.pt" --seed 5 --steps "$steps" --lr-drop "$drop"
  touch "$out/.stage5-done"
fi
# stage 6: the same run continued, the learning rates back at 1e-4 until DROP6
if [ ! -f "$out/.stage6-done" ]; then
  OPENBLAS_NUM_THREADS=1 "$ldtrack" train "${args[@]}" "${shared[@]}" -o "$out/small.pt" --seed 5 \
    --steps "$steps6" --lr-drop "$drop6" --lr 1e-4 --resume "$out/small.ckpt"
  touch "$out/.stage6-done"
fi
# stage 7: a new run warm-started from stage 6's weights, with the auxiliary centre-heatmap loss
# (a training option, so not a resume) and another sampling seed
s7=$out/stage7
train_run "$s7" "$out/small.pt" --seed 7 --heatmap-weight 1.0 --steps 14000 --lr-drop 11750
# stage 9: a new run from stage 7's weights with the quality focal loss on IoU-aware class targets
# (--quality-weight 1), another sampling seed, and the thresholds tuned for it on validation seeds
# (the track-box association, --adopt-iou and --reid-iou, was chosen after stage 10 on validation;
# like the thresholds it only goes into the JSON, which stage 10's average takes from stage 9)
stage9_recipe=(--heatmap-weight 1.0 --quality-weight 1.0 --inference-boxes 200 --sigma-cls 0.35
               --sigma-iou 0.4 --n-reid 5 --detect-nms-iou 0.5 --adopt-iou 0.5 --reid-iou 0.3)
train_run "$out/stage9" "$s7/small.pt" "${stage9_recipe[@]}" --seed 9 --steps 3250 --lr-drop 2500
# stage 10: stage 9's recipe continued from its weights for 2,000 steps with another sampling seed,
# then the element-wise mean of stage 9 and the continuation (a two-point weight soup)
train_run "$out/stage10/run" "$out/stage9/small.pt" "${stage9_recipe[@]}" --seed 10 --steps 2000 \
  --lr-drop 1500
"$ldtrack" average-weights "$out/stage9/small.pt" "$out/stage10/run/small.pt" \
  -o "$out/stage10/small.pt"
# the inference settings chosen after stage 10 on validation seeds, which live only in the JSON
# (MODEL_CARD.md, "eleventh session": the zoomed centre crop in every other frame with its own
# threshold, and detection support): the committed small.json's tracking section, so they cannot
# drift from what is committed
python3 - "$out/stage10/small.json" "$here/small.json" <<'EOF'
import json, os, sys
path, committed = sys.argv[1], sys.argv[2]
config = json.load(open(path))
config["tracking"].update(json.load(open(committed))["tracking"])
with open(path + ".tmp", "w") as f:
    f.write(json.dumps(config, indent=2, sort_keys=True) + "\n")
os.replace(path + ".tmp", path)
EOF
