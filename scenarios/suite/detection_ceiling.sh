#!/bin/bash
# Is a scenario bound by the detector or by the tracking? Per suite scenario (first test seed):
# the LDTrack detector's ceiling, the highest MODA (1 - (FP + FN) / GT) that any per-frame choice
# of its boxes reaches (a score threshold, then greedy NMS; error_taxonomy.py --ceiling), beside
# what LDTrack's tracking scores at its committed settings, and what the detector's boxes score
# at LDTrack's own sigma_cls / sigma_IoU (from the weights' JSON). A tracker near or above the
# ceiling needs a better detector; one well below it loses in its track management or its
# thresholds (the ceiling picks the best threshold per scenario, the tracker has one).
# Usage: scenarios/suite/detection_ceiling.sh OUT [FRAMES] [SCENARIO.yaml...]
#   OUT/<scenario>/tracked/      `ldtrack run --tracker ldtrack` at the committed settings
#   OUT/<scenario>/low/          `ldtrack run --detector ldtrack --save-detections` with the
#                                detector at OUT/low_thresholds.yaml (every box above 0.05, NMS
#                                0.95), so the ceiling can choose its own threshold and NMS
#   OUT/detection_ceiling.md     the table
# A part whose report.json exists is kept (delete it, or use a new OUT, to redo). Each scenario
# costs about two LDTrack runs (~45 s each for 4 cameras x 120 frames on one core).
# Environment:
#   LDTRACK_WEIGHTS  other LDTrack weights (default: the committed ones)
#   SEED             a seed for every scenario instead of its first test seed
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/suite_script_args.sh"
low=$out/low_thresholds.yaml
cat > "$low.tmp.$$" <<'EOF'
# detection_ceiling.sh: the LDTrack detector keeps every box above 0.05 with almost no NMS
ldtrack:
  sigma_cls: 0.05
  zoom_sigma: 0.05
  detect_nms_iou: 0.95
EOF
mv "$low.tmp.$$" "$low"
for f in "${scenarios[@]}"; do
  name=$(basename "$f" .yaml)
  seed=${SEED:-$(first_test_seed "$f")}
  if [ -z "$seed" ]; then echo "skip $name: no test_seeds"; continue; fi
  echo "== $name (seed $seed, $frames frames)"
  if [ ! -f "$out/$name/tracked/report.json" ]; then
    "$ldtrack" run "$f" --seed "$seed" --frames "$frames" --tracker ldtrack --detector sim \
      --no-video -q --force -o "$out/$name/tracked" "${weights[@]}" > /dev/null
  fi
  if [ ! -f "$out/$name/low/report.json" ]; then
    # SORT is only there because `run` needs a tracker; its scores at these thresholds mean nothing
    "$ldtrack" run "$f" --seed "$seed" --frames "$frames" --tracker sort --detector ldtrack \
      --save-detections --config "$low" --no-video -q --force -o "$out/$name/low" \
      "${weights[@]}" > /dev/null
  fi
done
config=${LDTRACK_WEIGHTS:-$here/../../tracker/ldtrack/weights/small.pt}
python3 - "$here" "$out" "${config%.pt}.json" > "$out/detection_ceiling.md.tmp.$$" <<'EOF'
import json, pathlib, sys
sys.path.insert(0, sys.argv[1])
from error_taxonomy import detection_ceiling, moda_at
out = pathlib.Path(sys.argv[2])
tracking = json.loads(pathlib.Path(sys.argv[3]).read_text())["tracking"]
sigma_cls, sigma_iou = tracking["sigma_cls"], tracking["sigma_iou"]
print("| scenario | GT | ceiling MODA | at score / NMS IoU | detector MODA at %g / %g | "
      "LDTrack MODA | LDTrack MOTA | LDTrack MODA - ceiling |" % (sigma_cls, sigma_iou))
print("|---|---:|---:|---|---:|---:|---:|---:|")
for d in sorted(p for p in out.iterdir() if (p / "low" / "report.json").exists()
                and (p / "tracked" / "report.json").exists()):
    best = detection_ceiling(str(d / "low"))
    if best is None:
        continue
    moda, score, nms, tp, fp, fn = best
    run = json.loads((d / "tracked" / "report.json").read_text())
    seq = run["trackers"]["ldtrack"]["sequences"]["COMBINED_SEQ"]
    fixed = moda_at(str(d / "low"), sigma_cls, sigma_iou)[0]
    print("| %s | %d | %.3f | %s / %s | %.3f | %.3f | %.3f | %+.3f |" % (
        d.name, tp + fn, moda, score, nms, fixed, seq["MODA"], seq["MOTA"], seq["MODA"] - moda))
EOF
mv "$out/detection_ceiling.md.tmp.$$" "$out/detection_ceiling.md"
echo "table: $out/detection_ceiling.md"
