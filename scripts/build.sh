#!/usr/bin/env bash
# Configures and builds stegnav into build/ (Release, tests on).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
jobs="${STEGNAV_JOBS:-$(nproc)}"
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release "$@"
cmake --build "$root/build" -j "$jobs"
