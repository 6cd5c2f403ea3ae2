#!/usr/bin/env bash
# The main job on the embedded default: install what is missing, build, then
# generate a small split (three furnished houses with built-in furniture, two
# GOAT-Bench-style episodes each), summarise it, render a contact sheet of
# one house, and evaluate STEGNav on the split with the offline reasoner
# (configs/default.json: the paper's settings at 256x256) into
# results/stegnav_default/, then regenerate the tables from that run.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/deps.sh"
# the binary only: scripts/test.sh builds the test suite
STEGNAV_BUILD_TARGET=stegnav "$root/scripts/build.sh"
stegnav="$root/build/stegnav"
cd "$root"

"$stegnav" gen-scenes --out . --count 3 --seed 1
"$stegnav" gen-episodes --scenes scenes/val --out episodes/goat_small --kind goat --episodes-per-scene 2 --seed 1
"$stegnav" dataset stats episodes/goat_small

first_scene="$(ls -d scenes/val/*/ | head -n 1)"
mkdir -p results
"$stegnav" scene-sheet "$first_scene" --out results/scene_sheet.png

# the evaluation: STEGNav (full) and the two baselines, each resumable, so a
# second run.sh carries on where one stopped
evaluate() {
  local run_dir="$1"
  shift
  local resume=()
  [ -f "$run_dir/manifest.json" ] && resume=(--resume)
  "$stegnav" eval --config configs/default.json --scenes scenes --episodes episodes/goat_small \
    --out "$run_dir" --threads 2 "${resume[@]}" "$@"
}
evaluate results/stegnav_default --trace-images
evaluate results/frontier_default --agent frontier
evaluate results/oracle_default --agent oracle
"$stegnav" tables results/stegnav_default results/frontier_default results/oracle_default --out results/tables
"$stegnav" report results/stegnav_default results/frontier_default results/oracle_default --out results/report
cat results/tables/main_results.md
echo
cat results/tables/errors.md
echo "run.sh: split in scenes/val and episodes/goat_small; contact sheet results/scene_sheet.png;"
echo "run.sh: run folders results/{stegnav,frontier,oracle}_default; tables in results/tables;"
echo "run.sh: the run report: results/report/index.html"
