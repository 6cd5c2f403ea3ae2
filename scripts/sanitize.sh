#!/usr/bin/env bash
# Builds the whole project and its tests with AddressSanitizer (leaks
# included) and UndefinedBehaviorSanitizer into build-asan/, then runs the
# test suite through ctest. Any sanitizer report fails the test that made it.
#   JOBS=N   parallel build and test jobs (default 2)
#   SANITIZE_OPT="..."  optimisation and debug flags (default "-O2 -g", the
#            RelWithDebInfo ones; .ci/run passes "-O1 -g1": line tables are
#            all the reports need, and the build is what CI's budget is spent on)
# Suppressions for uninstrumented system libraries, when any are needed, sit
# in tests/sanitizers/{lsan,ubsan}.supp (each entry says why).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$root/build-asan"
jobs="${JOBS:-2}"
# the same packages as scripts/test.sh (the suite includes the report's browser
# test and the one-node Slurm cluster); gcc's libasan and libubsan come with
# build-essential
"$root/scripts/deps.sh" browser slurm

flags="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
opt="${SANITIZE_OPT:--O2 -g}"
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)

# the test listing (catch_discover_tests) runs the instrumented executables
# at build time, so the options apply to the build as well
asan="detect_leaks=1:abort_on_error=0"
ubsan="print_stacktrace=1:halt_on_error=1"
lsan="print_suppressions=0"
[ -f "$root/tests/sanitizers/lsan.supp" ] && lsan="$lsan:suppressions=$root/tests/sanitizers/lsan.supp"
[ -f "$root/tests/sanitizers/ubsan.supp" ] && ubsan="$ubsan:suppressions=$root/tests/sanitizers/ubsan.supp"
export ASAN_OPTIONS="$asan" UBSAN_OPTIONS="$ubsan" LSAN_OPTIONS="$lsan"

start=$(date +%s)
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo "${launcher[@]}" \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$opt -DNDEBUG" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined"
cmake --build "$build" -j "$jobs"
built=$(date +%s)
echo "sanitize: build took $((built - start)) s"

cd "$build"
status=0
echo "sanitize: $(ctest -N | sed -n 's/^Total Tests: //p') tests"
ctest --output-on-failure -j "$jobs" --timeout 1800 || status=$?
echo "sanitize: tests took $(( $(date +%s) - built )) s (ctest exit $status)"
exit $status
