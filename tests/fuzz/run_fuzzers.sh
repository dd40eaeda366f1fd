#!/usr/bin/env bash
# Runs each libFuzzer target for SECONDS on its seed corpus and fails on the first finding.
# Usage: tests/fuzz/run_fuzzers.sh BUILD_DIR SECONDS [TARGET ...]   (default: every target)
#   BUILD_DIR: a build configured with -DLDTRACK_BUILD_FUZZERS=ON (tests/fuzz/README.md)
# The seed corpus of a target is tests/fuzz/corpus/<target>/ (hand-written seeds and past
# findings) plus the repository's own inputs of that kind (the scenario suite, the URDF, the MOT
# test data). New inputs the fuzzer finds go to a scratch folder, not into the repository; a crash,
# leak, timeout or out-of-memory leaves its input in BUILD_DIR/fuzz-findings/ and exits 1.
# FUZZ_SEED (default 1) seeds libFuzzer's mutations, so a CI run can be repeated.
set -euo pipefail
if [ $# -lt 2 ]; then sed -n '2,9p' "$0"; exit 2; fi
root="$(cd "$(dirname "$0")/../.." && pwd)"
build="$1"; seconds="$2"; shift 2
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=(mot_text seqinfo scenario run_config expectations urdf)
fi
findings="$build/fuzz-findings"
mkdir -p "$findings"

# the repository's own inputs for a target, one path per line (files larger than the fuzzer's
# max_len are read truncated, which is fine for a seed)
repo_seeds() {
  case "$1" in
    mot_text) find "$root/tests/data/oracle" "$root/tests/data/peer/mot15/TUD-Campus" -name '*.txt' ;;
    seqinfo) find "$root/tests/data" -name seqinfo.ini ;;
    scenario | expectations) find "$root/scenarios/suite" "$root/tests/data" -name '*.yaml' ;;
    run_config) ;;
    urdf) echo "$root/robot/urdf/service_robot.urdf" ;;
  esac
}

status=0
for t in "${targets[@]}"; do
  exe="$build/tests/fuzz/${t}_fuzzer"
  if [ ! -x "$exe" ]; then echo "run_fuzzers: $exe not built" >&2; exit 2; fi
  work="$(mktemp -d)"
  cp "$root/tests/fuzz/corpus/$t/"* "$work/" 2>/dev/null || true
  while IFS= read -r f; do cp "$f" "$work/seed-$(basename "$(dirname "$f")")-$(basename "$f")"; done \
    < <(repo_seeds "$t")
  echo "== $t: $(ls "$work" | wc -l) seeds, ${seconds} s"
  # -rss_limit_mb: an input that makes a reader allocate gigabytes is a finding (issue 13 case 6)
  if ! LSAN_OPTIONS="suppressions=$root/tests/sanitizer/lsan.supp" "$exe" "$work" \
      -max_total_time="$seconds" -max_len=16384 -rss_limit_mb=2048 -timeout=20 \
      -seed="${FUZZ_SEED:-1}" \
      -print_final_stats=1 -artifact_prefix="$findings/$t-" 2> "$findings/$t.log"; then
    echo "run_fuzzers: $t found a problem: $(grep -m1 -E 'ERROR|SUMMARY|deadly' "$findings/$t.log")" >&2
    ls "$findings" | grep "^$t-" >&2 || true
    status=1
  fi
  grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb|^#[0-9]+.*DONE" "$findings/$t.log" | tr '\n' ' '
  echo "corpus now $(ls "$work" | wc -l)"
  rm -rf "$work"
done
exit $status
