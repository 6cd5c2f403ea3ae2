#!/usr/bin/env bash
# One task of a Slurm job array: `stegnav eval --shard $SLURM_ARRAY_TASK_ID/$SHARDS`
# of a split into its own run folder, $OUT/shard-<i>of<N>. Submit it with
# scripts/slurm/submit.sh, which sets --array=0-(SHARDS-1) and queues the
# merge after it (see scripts/slurm/README.md).
#
# Parameters (environment variables):
#   SCENES    folder holding the scenes (as for `stegnav eval --scenes`)      required
#   EPISODES  the split folder (content/*.json.gz)                             required
#   OUT       where the shard folders go                                       required
#   SHARDS    number of array tasks N                                          required
#   CONFIG    profile                               default configs/default.json
#   THREADS   episodes in parallel inside a task    default $SLURM_CPUS_PER_TASK or 1
#   STEGNAV_ROOT  the source tree (configs/ is read from there)   default $SLURM_SUBMIT_DIR
#   STEGNAV_BIN   the binary                        default $STEGNAV_ROOT/build/stegnav
#   EVAL_ARGS     more `stegnav eval` options, split on spaces (e.g. "--agent frontier")
#
# A task that finds its folder already holding a manifest (a requeued or
# re-submitted task) resumes it, so no finished episode is run twice.
#SBATCH --job-name=stegnav-eval
#SBATCH --nodes=1
#SBATCH --ntasks=1
#SBATCH --time=04:00:00
#SBATCH --requeue
set -euo pipefail

fail() { echo "eval_array.sbatch: $*" >&2; exit 1; }
: "${SCENES:?eval_array.sbatch: set SCENES}"
: "${EPISODES:?eval_array.sbatch: set EPISODES}"
: "${OUT:?eval_array.sbatch: set OUT}"
: "${SHARDS:?eval_array.sbatch: set SHARDS}"
: "${SLURM_ARRAY_TASK_ID:?eval_array.sbatch: not an array task (submit with scripts/slurm/submit.sh)}"
CONFIG="${CONFIG:-configs/default.json}"
THREADS="${THREADS:-${SLURM_CPUS_PER_TASK:-1}}"
STEGNAV_ROOT="${STEGNAV_ROOT:-${SLURM_SUBMIT_DIR:-$PWD}}"
STEGNAV_BIN="${STEGNAV_BIN:-$STEGNAV_ROOT/build/stegnav}"
# relative paths (SCENES, EPISODES, OUT, CONFIG, STEGNAV_BIN) are taken from the source tree
cd "$STEGNAV_ROOT"
[ -x "$STEGNAV_BIN" ] || fail "$STEGNAV_BIN: no stegnav binary (build it, or set STEGNAV_BIN)"
[[ "$SHARDS" =~ ^[1-9][0-9]*$ ]] || fail "SHARDS=$SHARDS: must be a positive integer"
[[ "$THREADS" =~ ^[1-9][0-9]*$ ]] || fail "THREADS=$THREADS: must be a positive integer"
task="$SLURM_ARRAY_TASK_ID"
(( task < SHARDS )) || fail "array task $task is not below SHARDS=$SHARDS"

extra=()
if [ -n "${EVAL_ARGS:-}" ]; then read -r -a extra <<<"$EVAL_ARGS"; fi
run_dir="$OUT/shard-${task}of${SHARDS}"
resume=()
[ -f "$run_dir/manifest.json" ] && resume=(--resume)
mkdir -p "$OUT"
echo "eval_array.sbatch: shard $task/$SHARDS on $(hostname) into $run_dir ${resume[*]+${resume[*]}}" >&2
# ${a[@]+"${a[@]}"}: empty arrays under set -u on bash < 4.4 too
exec "$STEGNAV_BIN" eval --config "$CONFIG" --scenes "$SCENES" --episodes "$EPISODES" \
  --out "$run_dir" --threads "$THREADS" --shard "$task/$SHARDS" ${resume[@]+"${resume[@]}"} ${extra[@]+"${extra[@]}"}
