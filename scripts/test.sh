#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite through ctest.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
# the suite includes the report's browser test and a one-node Slurm cluster
"$root/scripts/deps.sh" browser slurm
# no benchmark helpers: the suite does not need them
"$root/scripts/build.sh" -DSTEGNAV_BENCHMARKS=OFF
cd "$root/build"
ctest --output-on-failure -j "${STEGNAV_TEST_JOBS:-2}" --timeout 900
