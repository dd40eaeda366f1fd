#!/bin/bash
# LDTrack's validation protocol (how the model card chose every stage): `ldtrack tune` over the 11
# validation scenarios (rcpc1-3, iod, isrt, the crossing, furniture, the lighting step, ktp still,
# similar clothing, the default corridor), front camera, 90 frames, on seeds that are in no
# scenario's train_seeds or test_seeds list (3, 4, 5; 6 and 8 are free as well; 7 is the README's
# main job), combined over the scenarios per seed, then averaged over the seeds.
# Usage: scenarios/suite/validate_ldtrack.sh OUT [SEED...]     (seeds default: 3 4 5)
#   OUT/s<SEED>/          the `ldtrack tune` output of that seed (tune.md, tune.csv, ...)
#   OUT/validation.md     per grid point: MOTA per seed, the seed means of MOTA, IDF1 and HOTA,
#                         the sums of FP, FN and IDSW
# A seed whose tune.csv exists is kept (delete it, or use a new OUT, to redo), so an interrupted
# run resumes where it stopped; kept seeds of another grid or other scenarios are refused.
# Environment:
#   LDTRACK_WEIGHTS  other LDTrack weights (default: the committed ones)
#   LDTRACK_BIN      the binary (default build/ldtrack)
#   GRID             tune grid arguments (default: the weights' own sigma_cls and sigma_iou, one
#                    point), e.g. GRID="--grid sigma_cls=0.3,0.35,0.4 --grid sigma_iou=0.4"
#   FRAMES           frames per scenario (default 90)
#   CAMERAS          camera subset, comma-separated (default front; "all": every camera of each
#                    scenario, about four times as long)
#   SCENARIOS        suite scenario names, space-separated, instead of the 11 above, e.g. the robot
#                    motion set that chooses the camera-motion rules (none of the 11 turns within
#                    90 frames): SCENARIOS="rcpc1_guide_corridor ktp_office_rotation
#                    ktp_office_arc ktp_office_translation isrt_campus_poses" FRAMES=150
#                    CAMERAS=all (rcpc1's robot turns at its corner in frames 98-120)
# One seed takes about 4 minutes on one core of a 2-core machine at one grid point.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
ldtrack=${LDTRACK_BIN:-$here/../../build/ldtrack}
out=${1:?usage: $0 OUT [SEED...]}
shift
seeds=("$@")
[ ${#seeds[@]} -gt 0 ] || seeds=(3 4 5)
weights_file=${LDTRACK_WEIGHTS:-$here/../../tracker/ldtrack/weights/small.pt}
json=${weights_file%.pt}.json
[ -f "$weights_file" ] || { echo "$0: $weights_file: no such weights file" >&2; exit 2; }
[ -f "$json" ] || { echo "$0: $json: no such file (the weights' config)" >&2; exit 2; }
if [ -n "${GRID:-}" ]; then
  read -r -a grid <<< "$GRID"
else
  # a command substitution, so that set -e stops on a JSON it cannot read
  thresholds=$(python3 -c 'import json, sys
try:
    t = json.load(open(sys.argv[1]))["tracking"]
    print(float(t["sigma_cls"]), float(t["sigma_iou"]))
except (OSError, ValueError, KeyError, TypeError) as e:
    sys.exit("%s: no tracking.sigma_cls / sigma_iou to validate at (%s: %s)"
             % (sys.argv[1], type(e).__name__, e))' "$json")
  read -r cls iou <<< "$thresholds"
  grid=(--grid "sigma_cls=$cls" --grid "sigma_iou=$iou")
fi
cameras=(--cameras "${CAMERAS:-front}")
[ "${CAMERAS:-front}" = all ] && cameras=()
names=(rcpc1_guide_corridor rcpc2_conference_crowd rcpc3_poster_room iod_hallway_groups
  isrt_campus_poses focus_crossing_occlusion focus_furniture_occlusion focus_lighting_step
  ktp_office_still focus_similar_clothing default)
if [ -n "${SCENARIOS:-}" ]; then
  read -r -a names <<< "$SCENARIOS"
  [ ${#names[@]} -gt 0 ] || { echo "$0: SCENARIOS names no scenario" >&2; exit 2; }
fi
yaml=()
for name in "${names[@]}"; do
  [ -f "$here/$name.yaml" ] || { echo "$0: SCENARIOS: '$name' is not a suite scenario (no $here/$name.yaml)" >&2; exit 2; }
  yaml+=("$here/$name.yaml")
done
mkdir -p "$out"
for seed in "${seeds[@]}"; do
  [[ "$seed" =~ ^[0-9]+$ ]] || { echo "$0: seed '$seed' is not a whole number" >&2; exit 2; }
  [ -f "$out/s$seed/tune.csv" ] && continue
  echo "== seed $seed"
  OPENBLAS_NUM_THREADS=1 LDTRACK_THREADS=1 "$ldtrack" tune "${yaml[@]}" --tracker ldtrack \
    "${grid[@]}" --metric MOTA --frames "${FRAMES:-90}" "${cameras[@]}" --seed "$seed" \
    --ldtrack-weights "$weights_file" -o "$out/s$seed.tmp"
  rm -rf "$out/s$seed"
  mv "$out/s$seed.tmp" "$out/s$seed"
done
VALIDATE_YAML="${yaml[*]}" python3 - "$out" "${seeds[@]}" > "$out/validation.md.tmp" <<'EOF'
import csv, json, os, pathlib, re, sys
out, seeds = pathlib.Path(sys.argv[1]), sys.argv[2:]
runs = {s: list(csv.DictReader(open(out / f"s{s}" / "tune.csv"))) for s in seeds}
metrics = {"point", "HOTA", "MOTA", "IDF1", "MOTP", "IDSW", "FP", "FN"}
params = [k for k in runs[seeds[0]][0] if k not in metrics]
# seeds kept from an earlier run may have another grid: refuse to put their rows side by side
points = lambda s: [[r.get(p) for p in params] for r in runs[s]]
for s in seeds[1:]:
    if points(s) != points(seeds[0]):
        sys.exit("%s: grid points differ from %s (kept from an earlier run with another GRID?); "
                 "delete it or use a new OUT" % (out / f"s{s}" / "tune.csv",
                                                 out / f"s{seeds[0]}" / "tune.csv"))
# ... or other scenarios (SCENARIOS): tune.json names them as name@seed, by their `name:` field
def scenario_names(s):
    return [n.rsplit("@", 1)[0] for n in json.load(open(out / f"s{s}" / "tune.json"))["scenarios"]]
def declared_name(yaml):
    found = re.search(r"^name:\s*(\S+)", open(yaml).read(), re.M)
    if not found:
        sys.exit("%s: no top-level `name:` field" % yaml)
    return found.group(1)
asked = [declared_name(y) for y in os.environ["VALIDATE_YAML"].split()]
if scenario_names(seeds[0]) != asked:
    sys.exit("%s: its scenarios (%s) are not the ones asked for (%s): delete it or use a new OUT"
             % (out / f"s{seeds[0]}" / "tune.json", " ".join(scenario_names(seeds[0])),
                " ".join(asked)))
for s in seeds[1:]:
    if scenario_names(s) != scenario_names(seeds[0]):
        sys.exit("%s: scenarios differ from %s (kept from an earlier run with other SCENARIOS?); "
                 "delete it or use a new OUT" % (out / f"s{s}" / "tune.json",
                                                 out / f"s{seeds[0]}" / "tune.json"))
print("| " + " | ".join(params) + " | " + " | ".join(f"MOTA s{s}" for s in seeds) +
      " | mean MOTA | IDF1 | HOTA | FP | FN | IDSW |")
print("|" + "---|" * len(params) + "---:|" * (len(seeds) + 6))
for i, row in enumerate(runs[seeds[0]]):
    rows = [runs[s][i] for s in seeds]
    mean = lambda k: sum(float(r[k]) for r in rows) / len(rows)
    total = lambda k: sum(int(float(r[k])) for r in rows)
    print("| " + " | ".join(row[p] for p in params) + " | " +
          " | ".join("%.4f" % float(r["MOTA"]) for r in rows) +
          " | %.4f | %.4f | %.4f | %d | %d | %d |" % (mean("MOTA"), mean("IDF1"), mean("HOTA"),
                                                      total("FP"), total("FN"), total("IDSW")))
EOF
mv "$out/validation.md.tmp" "$out/validation.md"
cat "$out/validation.md"
