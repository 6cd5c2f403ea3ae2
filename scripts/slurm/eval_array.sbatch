#!/usr/bin/env bash
# One task of the Slurm job array that scripts/slurm/submit.sh submits: shard
# $SLURM_ARRAY_TASK_ID of N of a split, into its own run folder OUT/shard-<i>of<N>.
#
#   sbatch --array=0-(N-1) --chdir=SOURCE_TREE eval_array.sbatch STEGNAV OUT N [EVAL_OPTION...]
#
#   STEGNAV      the stegnav binary
#   OUT          where the shard folders go (OUT/shard-<i>of<N>)
#   N            the number of shards (the array's size)
#   EVAL_OPTION  passed on to `stegnav eval` (--config, --scenes, --episodes, --threads, ...)
#
# It runs `STEGNAV eval EVAL_OPTION... --shard i/N --out OUT/shard-<i>of<N>` in
# the job's working folder (the source tree: configs/ is read from there). A
# task that finds its folder already holding a manifest (requeued, or
# submitted again) adds --resume, so no finished episode runs twice.
#SBATCH --job-name=stegnav-eval
#SBATCH --nodes=1
#SBATCH --ntasks=1
#SBATCH --time=04:00:00
#SBATCH --requeue
set -euo pipefail

fail() { echo "eval_array.sbatch: $*" >&2; exit 1; }
[ $# -ge 3 ] || fail "usage: eval_array.sbatch STEGNAV OUT N [EVAL_OPTION...] (submit it with scripts/slurm/submit.sh)"
stegnav="$1" out="$2" shards="$3"
shift 3
task="${SLURM_ARRAY_TASK_ID:?eval_array.sbatch: not an array task (submit it with scripts/slurm/submit.sh)}"
[ -x "$stegnav" ] || fail "$stegnav: no stegnav binary"
[[ "$shards" =~ ^[1-9][0-9]*$ ]] || fail "N=$shards: must be a positive integer"
(( task < shards )) || fail "array task $task is not below N=$shards"

run_dir="$out/shard-${task}of${shards}"
resume=()
[ -f "$run_dir/manifest.json" ] && resume=(--resume)
mkdir -p "$out"
echo "eval_array.sbatch: shard $task/$shards on $(hostname) into $run_dir ${resume[*]+${resume[*]}}" >&2
# ${a[@]+"${a[@]}"}: empty arrays under set -u on bash < 4.4 too
exec "$stegnav" eval "$@" --shard "$task/$shards" --out "$run_dir" ${resume[@]+"${resume[@]}"}
