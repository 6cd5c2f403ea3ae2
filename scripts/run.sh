#!/usr/bin/env bash
# The main job on the embedded default: install what is missing, build, then
# generate a small split (three furnished houses with built-in furniture, two
# GOAT-Bench-style episodes each), summarise it, and render a first view and a
# contact sheet of one house.
# (Evaluating STEGNav on the split with the offline reasoner joins this script
# with the agent and the evaluation runner.)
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
echo "run.sh: split in scenes/val and episodes/goat_small; contact sheet results/scene_sheet.png"
