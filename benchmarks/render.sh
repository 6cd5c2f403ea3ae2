#!/usr/bin/env bash
# Render benchmark: writes the synthetic 300k-triangle scene (and, when given,
# uses a generated house instead) and runs `stegnav bench render`.
#   benchmarks/render.sh [SCENE.glb] [--json]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$root/build"
scene="${1:-}"
if [ -z "$scene" ] || [ "${scene#--}" != "$scene" ]; then
  dir="$(mktemp -d)"
  trap 'rm -rf "$dir"' EXIT
  "$build/write_bench_scene" "$dir" 300000 >&2
  scene="$dir/bench.glb"
else
  shift
fi
"$build/stegnav" bench render --scene "$scene" "$@"
