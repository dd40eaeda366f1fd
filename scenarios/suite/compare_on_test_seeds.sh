#!/bin/bash
# Paper's Table 1 on this suite: every suite scenario at its first test seed, LDTrack against SORT,
# DeepSORT and ByteTrack fed by the LDTrack detector, and the baselines fed by the sim detector.
# Usage: scenarios/suite/compare_on_test_seeds.sh OUT [FRAMES] [SCENARIO.yaml...]
#   OUT/<scenario>/ldtrack_detector/   LDTrack and the baselines on the LDTrack detector (defaults)
#   OUT/<scenario>/ldtrack_matched/    the baselines on the LDTrack detector with MATCHED_CONFIG
#   OUT/<scenario>/sim_detector/       the baselines on the sim detector
#   OUT/table1.md                      the table (scenarios/suite/table1.py OUT)
# Each is an `ldtrack run` output (report.md, report.json). FRAMES (default 120) caps each
# scenario's length. A part whose report.json exists is kept (delete it, or use a new OUT, to redo).
# Environment:
#   LDTRACK_WEIGHTS  other LDTrack weights (default: the committed ones)
#   MATCHED_CONFIG   run config for ldtrack_matched (default: scenarios/configs/table1_matched_thresholds.yaml)
#   PARTS            which parts to run, default "ld matched sim"
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/suite_script_args.sh"
parts=" ${PARTS:-ld matched sim} "
matched=${MATCHED_CONFIG:-$here/../configs/table1_matched_thresholds.yaml}
for f in "${scenarios[@]}"; do
  name=$(basename "$f" .yaml)
  seed=$(first_test_seed "$f")
  if [ -z "$seed" ]; then echo "skip $name: no test_seeds"; continue; fi
  echo "== $name (test seed $seed, $frames frames)"
  run() {  # run PART OUTDIR ARGS...
    local part=$1 dir=$2; shift 2
    [[ "$parts" == *" $part "* ]] || return 0
    [ -f "$dir/report.json" ] && return 0
    "$ldtrack" run "$f" --seed "$seed" --frames "$frames" --no-video -q --force -o "$dir" "$@"
  }
  run ld "$out/$name/ldtrack_detector" --tracker ldtrack,sort,deepsort,bytetrack --detector ldtrack \
    "${weights[@]}"
  run matched "$out/$name/ldtrack_matched" --tracker sort,deepsort,bytetrack --detector ldtrack \
    --config "$matched" "${weights[@]}"
  run sim "$out/$name/sim_detector" --tracker sort,deepsort,bytetrack --detector sim
done
python3 "$here/table1.py" "$out" > "$out/table1.md.tmp" && mv "$out/table1.md.tmp" "$out/table1.md"
echo "table: $out/table1.md"
