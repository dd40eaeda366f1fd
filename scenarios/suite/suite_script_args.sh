# Sourced by the suite scripts (compare_on_test_seeds.sh, detection_alone.sh): reads their common
# arguments OUT [FRAMES] [SCENARIO.yaml...] and environment, and sets
#   ldtrack    the binary (LDTRACK_BIN, default build/ldtrack)
#   out        OUT (created)
#   frames     FRAMES, default 120
#   scenarios  the SCENARIO files (default: every suite yaml)
#   weights    (--ldtrack-weights LDTRACK_WEIGHTS) when LDTRACK_WEIGHTS is set, else empty
# and defines first_test_seed FILE (the first entry of the scenario's test_seeds, or nothing).
# Expects `here` (the suite folder) and "$@" of the calling script.
ldtrack=${LDTRACK_BIN:-$here/../../build/ldtrack}
out=${1:?usage: $0 OUT [FRAMES] [SCENARIO.yaml...]}
frames=${2:-120}
shift $(( $# >= 2 ? 2 : 1 ))
scenarios=("$@")
[ ${#scenarios[@]} -gt 0 ] || scenarios=("$here"/*.yaml)
mkdir -p "$out"
weights=()
if [ -n "${LDTRACK_WEIGHTS:-}" ]; then weights=(--ldtrack-weights "$LDTRACK_WEIGHTS"); fi

first_test_seed() {
  sed -n 's/^test_seeds: *\[ *\([0-9]*\).*/\1/p' "$1"
}
