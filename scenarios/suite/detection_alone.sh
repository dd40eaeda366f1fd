#!/bin/bash
# Detection and tracking measured apart, per suite scenario: the LDTrack detector's boxes scored
# alone (DetRe, DetPr, DetA: `ldtrack run --save-detections`, then `ldtrack eval` on them, no
# tracking) beside LDTrack's tracking (MOTA, IDF1, HOTA), on each scenario's first test seed.
# Usage: scenarios/suite/detection_alone.sh OUT [FRAMES] [SCENARIO.yaml...]
#   OUT/<scenario>/                    the `ldtrack run` output (detections/<seq>.txt included)
#   OUT/<scenario>/detections.json     `ldtrack eval` of the detections
#   OUT/detection_alone.md             the table
# A scenario whose detections.json exists is kept (delete it, or use a new OUT, to redo).
# Environment:
#   LDTRACK_WEIGHTS  other LDTrack weights (default: the committed ones)
#   SEED             a seed for every scenario instead of its first test seed (e.g. 3 or 4: the
#                    validation seeds, in no scenario's train or test list)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/suite_script_args.sh"
for f in "${scenarios[@]}"; do
  name=$(basename "$f" .yaml)
  seed=${SEED:-$(first_test_seed "$f")}
  if [ -z "$seed" ]; then echo "skip $name: no test_seeds"; continue; fi
  dir="$out/$name"
  [ -f "$dir/detections.json" ] && continue
  echo "== $name (seed $seed, $frames frames)"
  "$ldtrack" run "$f" --seed "$seed" --frames "$frames" --tracker ldtrack --detector ldtrack \
    --save-detections --no-video -q --force -o "$dir" "${weights[@]}" > /dev/null
  "$ldtrack" eval --gt "$dir/gt" --res "$dir/detections" --json "$dir/detections.json.tmp" > /dev/null
  mv "$dir/detections.json.tmp" "$dir/detections.json"
done
python3 - "$out" > "$out/detection_alone.md.tmp" <<'EOF'
import json, pathlib, sys
out = pathlib.Path(sys.argv[1])
print("| scenario | DetRe | DetPr | DetA | CLR_Re | CLR_Pr | LDTrack MOTA | IDF1 | HOTA | IDSW |")
print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
for d in sorted(p for p in out.iterdir() if (p / "detections.json").exists()):
    det = json.loads((d / "detections.json").read_text())["sequences"]["COMBINED_SEQ"]
    run = json.loads((d / "report.json").read_text())["trackers"]["ldtrack"]["sequences"]["COMBINED_SEQ"]
    print("| %s | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %d |" % (
        d.name, det["DetRe"], det["DetPr"], det["DetA"], det["CLR_Re"], det["CLR_Pr"],
        run["MOTA"], run["IDF1"], run["HOTA"], run["IDSW"]))
EOF
mv "$out/detection_alone.md.tmp" "$out/detection_alone.md"
echo "table: $out/detection_alone.md"
