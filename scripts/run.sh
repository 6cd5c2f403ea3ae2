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
"$root/scripts/build.sh"
stegnav="$root/build/stegnav"
cd "$root"

"$stegnav" gen-scenes --out . --count 3 --seed 1
"$stegnav" gen-episodes --scenes scenes/val --out episodes/goat_small --kind goat --episodes-per-scene 2 --seed 1
"$stegnav" dataset stats episodes/goat_small

first_scene="$(ls -d scenes/val/*/ | head -n 1)"
mkdir -p results
"$stegnav" scene-sheet "$first_scene" --out results/scene_sheet.png

# the evaluation: resumable, so a second run.sh carries on where one stopped
run_dir=results/stegnav_default
resume=()
[ -f "$run_dir/manifest.json" ] && resume=(--resume)
"$stegnav" eval --config configs/default.json --scenes scenes --episodes episodes/goat_small \
  --out "$run_dir" "${resume[@]}"
if "$stegnav" tables --help >/dev/null 2>&1; then
  "$stegnav" tables "$run_dir" --out results/tables
fi
echo "run.sh: split in scenes/val and episodes/goat_small; contact sheet results/scene_sheet.png;"
echo "run.sh: run folder $run_dir (summary.json, subtasks.jsonl, traces/)"
