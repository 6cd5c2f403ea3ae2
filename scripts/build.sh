#!/usr/bin/env bash
# Configures and builds stegnav into build/ (Release, tests on).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
jobs="${STEGNAV_JOBS:-$(nproc)}"
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release "$@"
# STEGNAV_BUILD_TARGET=stegnav builds only the binary (scripts/run.sh), not the tests
target=()
[ -n "${STEGNAV_BUILD_TARGET:-}" ] && target=(--target "$STEGNAV_BUILD_TARGET")
cmake --build "$root/build" -j "$jobs" "${target[@]}"
