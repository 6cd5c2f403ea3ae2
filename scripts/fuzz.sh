#!/usr/bin/env bash
# Builds the libFuzzer targets in the instrumented build build-asan/ (clang,
# ASan+UBSan, STEGNAV_FUZZ=ON: scripts/lib/instrumented_build.sh, the build
# scripts/sanitize.sh runs the suite in; after it, nothing is rebuilt) and
# runs each on its seed corpus tests/fuzz/corpus/<what>/.
#   scripts/fuzz.sh [what ...]    default: every target (fuzz_<what>)
#   FUZZ_SECONDS=N                time per target (default 20: CI's short run)
#   FUZZ_RUNS=N                   executions per target instead of a time
#   JOBS=N                        build jobs (default 2)
#   SANITIZE_OPT="..."            optimisation and debug flags (default "-O1 -g1")
# Inputs found to add coverage go to build-asan/corpus/<what>/ (the seeds in
# the source tree stay as they are). A crash, leak, timeout or sanitizer
# report leaves its input in build-asan/artifacts/<what>/ and fails the script.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=(goat_episode objectnav_episode semantic_txt navmesh properties vlm_replies openai_response config)
fi
"$root/scripts/deps.sh" fuzz
# shellcheck source=lib/instrumented_build.sh
source "$root/scripts/lib/instrumented_build.sh"
build="$instrumented_dir"
instrumented_build --target "${targets[@]/#/fuzz_}"

if [ -n "${FUZZ_RUNS:-}" ]; then
  limit=(-runs="$FUZZ_RUNS")
else
  limit=(-max_total_time="${FUZZ_SECONDS:-20}")
fi
instrumented_env
status=0
for what in "${targets[@]}"; do
  mkdir -p "$build/corpus/$what" "$build/artifacts/$what"
  log="$build/fuzz_$what.log"
  start=$(date +%s%N)
  result=0
  "$build/fuzz_$what" "${limit[@]}" -max_len=4096 -timeout=10 -print_final_stats=1 \
    -artifact_prefix="$build/artifacts/$what/" \
    "$build/corpus/$what" "$root/tests/fuzz/corpus/$what" >"$log" 2>&1 || result=$?
  tenths=$(( ($(date +%s%N) - start) / 100000000 ))
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  final=$(grep -E '^#[0-9]+' "$log" | tail -1 || true)
  printf 'fuzz_%s: %s executions in %d.%d s, exit %d: %s\n' "$what" "${runs:-?}" $((tenths / 10)) $((tenths % 10)) "$result" "$final"
  if [ "$result" -ne 0 ]; then
    status=1
    echo "fuzz_$what failed; the report (from $log):" >&2
    grep -E -A30 'ERROR: |runtime error|fuzz postcondition|deadly signal|uncaught|terminate' "$log" | head -60 >&2 || true
  fi
done
exit $status
