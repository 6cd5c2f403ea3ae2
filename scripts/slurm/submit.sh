#!/usr/bin/env bash
# Submits a split as a Slurm job array of SHARDS `stegnav eval --shard` tasks
# (scripts/slurm/eval_array.sbatch) and the merge that runs after all of them
# succeeded (scripts/slurm/merge.sbatch, --dependency=afterok:<array job>).
#
#   SCENES=scenes EPISODES=episodes/goat OUT=runs/full SHARDS=36 THREADS=2 \
#     scripts/slurm/submit.sh [extra sbatch options, e.g. --partition=cpu]
#
# Environment: SCENES, EPISODES, OUT, SHARDS (required), CONFIG, THREADS,
# EVAL_ARGS, MERGED, STEGNAV_ROOT, STEGNAV_BIN (see the two .sbatch files).
# Relative paths are taken from the source tree, STEGNAV_ROOT (default: the
# checkout holding this script). Prints the two job ids.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
: "${SCENES:?submit.sh: set SCENES}"
: "${EPISODES:?submit.sh: set EPISODES}"
: "${OUT:?submit.sh: set OUT}"
: "${SHARDS:?submit.sh: set SHARDS}"
[[ "$SHARDS" =~ ^[1-9][0-9]*$ ]] || { echo "submit.sh: SHARDS=$SHARDS: must be a positive integer" >&2; exit 1; }
export SCENES EPISODES OUT SHARDS
export CONFIG="${CONFIG:-configs/default.json}"
export THREADS="${THREADS:-2}"
export STEGNAV_ROOT="${STEGNAV_ROOT:-$(cd "$here/../.." && pwd)}"
export STEGNAV_BIN="${STEGNAV_BIN:-$STEGNAV_ROOT/build/stegnav}"
export EVAL_ARGS="${EVAL_ARGS:-}"
export MERGED="${MERGED:-$OUT/merged}"
command -v sbatch >/dev/null || { echo "submit.sh: sbatch not found (no Slurm here)" >&2; exit 1; }

logs="$STEGNAV_ROOT/${OUT}/slurm-logs"
[[ "$OUT" = /* ]] && logs="$OUT/slurm-logs"
mkdir -p "$logs"
cd "$STEGNAV_ROOT"
# --parsable prints "jobid" or "jobid;cluster"
array_job="$(sbatch --parsable --export=ALL --array="0-$((SHARDS - 1))" --cpus-per-task="$THREADS" \
  --output="$logs/eval-%A_%a.log" "$@" "$here/eval_array.sbatch")"
array_job="${array_job%%;*}"
merge_job="$(sbatch --parsable --export=ALL --dependency="afterok:$array_job" \
  --output="$logs/merge-%j.log" "$@" "$here/merge.sbatch")"
merge_job="${merge_job%%;*}"
echo "submit.sh: array job $array_job ($SHARDS shards into $OUT/shard-*of$SHARDS), merge job $merge_job into $MERGED"
