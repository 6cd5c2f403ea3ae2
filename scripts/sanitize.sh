#!/usr/bin/env bash
# Builds the whole project and its tests with AddressSanitizer (leaks
# included) and UndefinedBehaviorSanitizer, with clang, into build-asan/
# (scripts/lib/instrumented_build.sh: the same build serves scripts/fuzz.sh),
# then runs the test suite through ctest, one test per stage executable. Any
# sanitizer report fails the test that made it.
#   JOBS=N   parallel build and test jobs (default 2)
#   SANITIZE_OPT="..."  optimisation and debug flags (default "-O1 -g1")
# Suppressions for uninstrumented system libraries, when any are needed, sit
# in tests/sanitizers/{lsan,ubsan}.supp (each entry says why).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
# the suite's packages (the report's browser test, the one-node Slurm
# cluster) and clang's sanitizer runtimes
"$root/scripts/deps.sh" browser slurm fuzz
# shellcheck source=lib/instrumented_build.sh
source "$root/scripts/lib/instrumented_build.sh"
instrumented_env

start=$(date +%s)
instrumented_build
built=$(date +%s)
echo "sanitize: build took $((built - start)) s"

cd "$instrumented_dir"
status=0
# the system tests (report in Chromium, the Slurm cluster) run in the Release
# suite (scripts/test.sh) only: the binary's code they drive (eval, shards,
# merge, report) runs under the sanitizers in the cli and unit tests, and
# under ASan they would add some three minutes of a 30-minute CI budget
echo "sanitize: $(ctest -N -LE system | sed -n 's/^Total Tests: //p') tests (one per stage executable; label system left out)"
# four kills of the kill/resume test instead of ten: the same resume paths,
# some four minutes less under ASan (STEGNAV_KILLS, tests/cli/kill_resume_cli_test.cpp)
STEGNAV_KILLS="${STEGNAV_KILLS:-4}" ctest --output-on-failure -j "${JOBS:-2}" --timeout 3600 -LE system || status=$?
echo "sanitize: tests took $(( $(date +%s) - built )) s (ctest exit $status)"
exit $status
