#!/usr/bin/env bash
# The merge after the array: `stegnav merge $OUT/shard-*ofN --out $OUT/merged`.
# scripts/slurm/submit.sh queues it with --dependency=afterok:<array job>, so it
# starts only when every shard finished without error.
#
# Parameters (environment variables): OUT, SHARDS (as for eval_array.sbatch),
#   MERGED        the merged run folder             default $OUT/merged
#   STEGNAV_ROOT, STEGNAV_BIN                       as for eval_array.sbatch
#SBATCH --job-name=stegnav-merge
#SBATCH --nodes=1
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --time=00:15:00
set -euo pipefail

fail() { echo "merge.sbatch: $*" >&2; exit 1; }
: "${OUT:?merge.sbatch: set OUT}"
: "${SHARDS:?merge.sbatch: set SHARDS}"
[[ "$SHARDS" =~ ^[1-9][0-9]*$ ]] || fail "SHARDS=$SHARDS: must be a positive integer"
STEGNAV_ROOT="${STEGNAV_ROOT:-${SLURM_SUBMIT_DIR:-$PWD}}"
STEGNAV_BIN="${STEGNAV_BIN:-$STEGNAV_ROOT/build/stegnav}"
# relative paths (SCENES, EPISODES, OUT, CONFIG, STEGNAV_BIN) are taken from the source tree
cd "$STEGNAV_ROOT"
[ -x "$STEGNAV_BIN" ] || fail "$STEGNAV_BIN: no stegnav binary (build it, or set STEGNAV_BIN)"
MERGED="${MERGED:-$OUT/merged}"

shards=()
for ((i = 0; i < SHARDS; ++i)); do
  dir="$OUT/shard-${i}of${SHARDS}"
  [ -f "$dir/manifest.json" ] || fail "$dir/manifest.json: shard $i/$SHARDS did not start"
  shards+=("$dir")
done
"$STEGNAV_BIN" merge "${shards[@]}" --out "$MERGED"
