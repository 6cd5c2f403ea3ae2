#!/usr/bin/env bash
# The merge after the array (scripts/slurm/submit.sh queues it with
# --dependency=afterok:<array job>, so it starts only once every shard ended
# with exit code 0):
#
#   sbatch --chdir=SOURCE_TREE merge.sbatch STEGNAV OUT N
#
# runs `STEGNAV merge OUT/shard-0ofN ... OUT/shard-<N-1>ofN --out OUT/merged`.
#SBATCH --job-name=stegnav-merge
#SBATCH --nodes=1
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --time=00:15:00
set -euo pipefail

fail() { echo "merge.sbatch: $*" >&2; exit 1; }
[ $# -eq 3 ] || fail "usage: merge.sbatch STEGNAV OUT N (submit it with scripts/slurm/submit.sh)"
stegnav="$1" out="$2" shards="$3"
[ -x "$stegnav" ] || fail "$stegnav: no stegnav binary"
[[ "$shards" =~ ^[1-9][0-9]*$ ]] || fail "N=$shards: must be a positive integer"

folders=()
for ((i = 0; i < shards; ++i)); do
  folder="$out/shard-${i}of${shards}"
  [ -f "$folder/manifest.json" ] || fail "$folder/manifest.json: shard $i/$shards did not start"
  folders+=("$folder")
done
exec "$stegnav" merge "${folders[@]}" --out "$out/merged"
