# Sourced by scripts/sanitize.sh and scripts/fuzz.sh: configures and builds
# the one instrumented build both use, build-asan/: clang, AddressSanitizer
# (leaks included) and UndefinedBehaviorSanitizer over everything (libraries,
# tests, the binary), the libFuzzer targets (STEGNAV_FUZZ=ON, which adds
# coverage instrumentation to every stegnav library), and the tests as one
# ctest test per stage executable (STEGNAV_TESTS_PER_EXECUTABLE=ON: an
# instrumented process takes seconds to start, so one process per case
# would spend most of the run starting processes).
#   JOBS=N               parallel build jobs (default 2)
#   SANITIZE_OPT="..."   optimisation and debug flags (default "-O1 -g1": line
#                        tables are all the reports need)
# instrumented_build [cmake --build arguments...]

instrumented_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
instrumented_dir="$instrumented_root/build-asan"

# the sanitizers' options; the test listing is not run at build time here,
# but the fuzz targets and tests use these when run
instrumented_env() {
  local asan="detect_leaks=1:abort_on_error=0"
  local ubsan="print_stacktrace=1:halt_on_error=1"
  local lsan="print_suppressions=0"
  [ -f "$instrumented_root/tests/sanitizers/lsan.supp" ] && lsan="$lsan:suppressions=$instrumented_root/tests/sanitizers/lsan.supp"
  [ -f "$instrumented_root/tests/sanitizers/ubsan.supp" ] && ubsan="$ubsan:suppressions=$instrumented_root/tests/sanitizers/ubsan.supp"
  export ASAN_OPTIONS="$asan" UBSAN_OPTIONS="$ubsan" LSAN_OPTIONS="$lsan"
}

instrumented_build() {
  local flags="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
  local opt="${SANITIZE_OPT:--O1 -g1}"
  local launcher=()
  # ccache only where its cache persists (a developer's machine); CI never assumes it
  command -v ccache >/dev/null && [ -z "${CI:-}" ] && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  cmake -S "$instrumented_root" -B "$instrumented_dir" -DCMAKE_CXX_COMPILER=clang++ \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo "${launcher[@]}" \
    -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$opt -DNDEBUG" \
    -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
    -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" \
    -DSTEGNAV_FUZZ=ON -DSTEGNAV_TESTS_PER_EXECUTABLE=ON -DSTEGNAV_BENCHMARKS=OFF >/dev/null
  cmake --build "$instrumented_dir" -j "${JOBS:-2}" "$@"
}
