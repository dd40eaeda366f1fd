#!/bin/bash
# ldtrack on Slurm: one job array over the shards of a tune, regress or generate run, then (tune,
# regress) a merge job that starts when every shard has ended (afterany: a regress shard with
# failing cases exits 1, and the merge must still report them; a crashed shard makes the merge
# fail naming the missing items).
#
# Submit (from the repository root, on a login node):
#   LDTRACK_JOB=tune LDTRACK_SHARDS=8 LDTRACK_OUT=/shared/tune-crossing \
#   LDTRACK_ARGS="scenarios/suite/focus_crossing_occlusion.yaml --tracker bytetrack \
#                 --grid track_buffer=5,10,20,40 --grid match_thresh=0.7:0.9:0.05" \
#   scenarios/slurm/ldtrack_array.sbatch
# That call submits this same file twice: as the array (tasks 1..N, each `ldtrack $LDTRACK_JOB
# $LDTRACK_ARGS --shard K/N -o $LDTRACK_OUT/shard-K`) and as the merge job (`ldtrack merge
# $LDTRACK_OUT/shard-* -o $LDTRACK_OUT/merged`). For LDTRACK_JOB=generate the shards write
# disjoint OUT/seed-<seed>/ folders into $LDTRACK_OUT itself and no merge is needed.
#
# Settings (environment):
#   LDTRACK_JOB     tune | regress | generate
#   LDTRACK_ARGS    the command's arguments, without --shard and -o
#   LDTRACK_SHARDS  N, the number of array tasks (default 4)
#   LDTRACK_OUT     output folder on a file system every node sees
#   LDTRACK_BIN     the ldtrack binary (default build/ldtrack)
#   LDTRACK_SBATCH_ARGS  extra sbatch options for both jobs (partition, account, time, ...)
#SBATCH --job-name=ldtrack
#SBATCH --cpus-per-task=2
#SBATCH --output=slurm-%x-%A_%a.out
set -euo pipefail

: "${LDTRACK_JOB:?set LDTRACK_JOB to tune, regress or generate}"
: "${LDTRACK_OUT:?set LDTRACK_OUT to an output folder every node sees}"
LDTRACK_SHARDS="${LDTRACK_SHARDS:-4}"
LDTRACK_BIN="${LDTRACK_BIN:-build/ldtrack}"
LDTRACK_ARGS="${LDTRACK_ARGS:-}"
case "$LDTRACK_JOB" in tune|regress|generate) ;; *) echo "LDTRACK_JOB=$LDTRACK_JOB: expected tune, regress or generate" >&2; exit 2 ;; esac

if [[ -z "${SLURM_JOB_ID:-}" ]]; then
  # submission: the array, then the merge after all of it succeeded
  mkdir -p "$LDTRACK_OUT"
  self="$(readlink -f "$0")"
  array_id=$(sbatch --parsable ${LDTRACK_SBATCH_ARGS:-} --array="1-${LDTRACK_SHARDS}" \
             --output="$LDTRACK_OUT/slurm-shard-%a.out" --export=ALL,LDTRACK_ROLE=shard "$self")
  echo "array job $array_id: $LDTRACK_SHARDS shards of ldtrack $LDTRACK_JOB"
  if [[ "$LDTRACK_JOB" != generate ]]; then
    merge_id=$(sbatch --parsable ${LDTRACK_SBATCH_ARGS:-} --dependency="afterany:${array_id}" --job-name=ldtrack-merge \
               --output="$LDTRACK_OUT/slurm-merge.out" --export=ALL,LDTRACK_ROLE=merge "$self")
    echo "merge job $merge_id (after $array_id): $LDTRACK_OUT/merged"
  fi
  exit 0
fi

if [[ "${LDTRACK_ROLE:-shard}" == merge ]]; then
  shards=()
  for k in $(seq 1 "$LDTRACK_SHARDS"); do shards+=("$LDTRACK_OUT/shard-$k"); done
  extra=()
  [[ "$LDTRACK_JOB" == regress ]] && extra=(--junit "$LDTRACK_OUT/merged/junit.xml")
  exec "$LDTRACK_BIN" merge "${shards[@]}" -o "$LDTRACK_OUT/merged" "${extra[@]}"
fi

# one array task: shard K of N
k="${SLURM_ARRAY_TASK_ID:?not an array task}"
# shellcheck disable=SC2086  # LDTRACK_ARGS is a word list on purpose
if [[ "$LDTRACK_JOB" == generate ]]; then
  exec "$LDTRACK_BIN" generate $LDTRACK_ARGS -q --shard "$k/$LDTRACK_SHARDS" -o "$LDTRACK_OUT"
fi
exec "$LDTRACK_BIN" "$LDTRACK_JOB" $LDTRACK_ARGS -q --shard "$k/$LDTRACK_SHARDS" -o "$LDTRACK_OUT/shard-$k"
