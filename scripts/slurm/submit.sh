#!/usr/bin/env bash
# Submits a split as a Slurm job array of `stegnav eval --shard i/N` tasks
# (scripts/slurm/eval_array.sbatch) and the merge that runs after all of them
# succeeded (scripts/slurm/merge.sbatch, --dependency=afterok:<array job>).
#
#   scripts/slurm/submit.sh --scenes DIR --episodes DIR --out DIR --shards N
#       [--config FILE] [--threads T] [--sbatch OPTION]... [--wait [--poll S]]
#       [-- more stegnav eval options]
#
# Task i runs into OUT/shard-<i>of<N>, the merge into OUT/merged, logs go to
# OUT/slurm-logs/. The binary is $STEGNAV, else build/stegnav of the checkout
# holding this script; the jobs run in that checkout (configs/ is read from
# there). Relative paths are taken from the current directory. Prints the two
# job ids. With --wait it blocks until the merge has ended: exit 0 when it
# succeeded, 1 when an array task or the merge failed (the failed tasks are
# named and the merge, which afterok would leave pending forever, cancelled).
# Bad arguments: one line on stderr, exit 2. See scripts/slurm/README.md.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"

usage_line="usage: submit.sh --scenes DIR --episodes DIR --out DIR --shards N [--config FILE] [--threads T] [--sbatch OPTION]... [--wait [--poll S]] [-- eval options]"
bad() { echo "submit.sh: $*" >&2; exit 2; }
fail() { echo "submit.sh: $*" >&2; exit 1; }
say() { echo "submit.sh: $*"; }
# an absolute path for a path given relative to the current directory
absolute() { case "$1" in /*) printf '%s\n' "$1" ;; *) printf '%s\n' "$PWD/$1" ;; esac; }

scenes="" episodes="" out="" shards="" config="$root/configs/default.json" threads=2
wait_for_merge=0 poll=10
sbatch_options=() eval_options=()
while [ $# -gt 0 ]; do
  option="$1"
  case "$option" in
    --) shift; eval_options=("$@"); break ;;
    -h | --help) echo "$usage_line"; exit 0 ;;
    --wait) wait_for_merge=1; shift; continue ;;
    --scenes | --episodes | --out | --shards | --config | --threads | --sbatch | --poll) ;;
    --*=*) bad "$option: write the value as a separate argument ($usage_line)" ;;
    *) bad "unknown argument '$option' ($usage_line)" ;;
  esac
  [ $# -ge 2 ] || bad "$option needs a value"
  value="$2"
  shift 2
  case "$option" in
    --scenes) scenes="$value" ;;
    --episodes) episodes="$value" ;;
    --out) out="$value" ;;
    --shards) shards="$value" ;;
    --config) config="$value" ;;
    --threads) threads="$value" ;;
    --sbatch) sbatch_options+=("$value") ;;
    --poll) poll="$value" ;;
  esac
done

[ -n "$scenes" ] || bad "--scenes is required ($usage_line)"
[ -n "$episodes" ] || bad "--episodes is required ($usage_line)"
[ -n "$out" ] || bad "--out is required ($usage_line)"
[ -n "$shards" ] || bad "--shards is required ($usage_line)"
[[ "$shards" =~ ^[1-9][0-9]*$ ]] || bad "--shards $shards: must be a positive integer"
[[ "$threads" =~ ^[1-9][0-9]*$ ]] || bad "--threads $threads: must be a positive integer"
[[ "$poll" =~ ^[1-9][0-9]*$ ]] || bad "--poll $poll: must be a positive number of seconds"
scenes="$(absolute "$scenes")"
episodes="$(absolute "$episodes")"
out="$(absolute "$out")"
config="$(absolute "$config")"
[ -d "$scenes" ] || bad "--scenes $scenes: no such folder"
[ -d "$episodes" ] || bad "--episodes $episodes: no such folder"
[ -f "$config" ] || bad "--config $config: no such file"
[ ! -e "$out" ] || [ -d "$out" ] || bad "--out $out: exists and is not a folder"
merged="$out/merged"
[ ! -e "$merged/manifest.json" ] || bad "$merged already holds a merged run: remove it or choose another --out"

stegnav="$(absolute "${STEGNAV:-$root/build/stegnav}")"
[ -x "$stegnav" ] || fail "$stegnav: no stegnav binary (build it, or set STEGNAV)"
command -v sbatch >/dev/null || fail "sbatch not found (no Slurm client here)"

logs="$out/slurm-logs"
mkdir -p "$logs"
# --parsable prints "jobid" or "jobid;cluster"; --chdir runs the jobs in the
# source tree; sbatch passes the arguments after the script to it
array_job="$(sbatch --parsable --chdir="$root" --array="0-$((shards - 1))" --cpus-per-task="$threads" \
  --output="$logs/eval-%A_%a.log" ${sbatch_options[@]+"${sbatch_options[@]}"} "$here/eval_array.sbatch" \
  "$stegnav" "$out" "$shards" --config "$config" --scenes "$scenes" --episodes "$episodes" --threads "$threads" \
  ${eval_options[@]+"${eval_options[@]}"})" || fail "sbatch of the array failed"
array_job="${array_job%%;*}"
merge_job="$(sbatch --parsable --chdir="$root" --dependency="afterok:$array_job" \
  --output="$logs/merge-%j.log" ${sbatch_options[@]+"${sbatch_options[@]}"} "$here/merge.sbatch" \
  "$stegnav" "$out" "$shards")" || { scancel "$array_job" 2>/dev/null; fail "sbatch of the merge failed (array job $array_job cancelled)"; }
merge_job="${merge_job%%;*}"
say "array job $array_job ($shards shards into $out/shard-*of$shards), merge job $merge_job into $merged"
[ "$wait_for_merge" = 1 ] || exit 0

# --wait: poll until the merge has ended. `scontrol show job` knows finished
# jobs for MinJobAge (300 s by default); sacct, when accounting is on, later.

# "STATE EXITCODE" of a job that is no longer queued (empty when unknown)
final_state() {
  local job="$1" line state="" code=""
  line="$(scontrol -o show job "$job" 2>/dev/null | head -n 1)" || line=""
  if [[ "$line" =~ JobState=([A-Z_]+) ]]; then state="${BASH_REMATCH[1]}"; fi
  if [[ "$line" =~ ExitCode=([0-9:]+) ]]; then code="${BASH_REMATCH[1]}"; fi
  if [ -z "$state" ]; then
    line="$(sacct -n -X -P -j "$job" -o State,ExitCode 2>/dev/null | head -n 1)" || line=""
    state="${line%%|*}" state="${state%% *}" code="${line#*|}"
  fi
  [ -n "$state" ] && echo "$state ${code:-?}"
}

# the array's tasks that did not complete, "task:STATE:EXITCODE" each
failed_tasks() {
  local line task state code failed=()
  while IFS= read -r line; do
    [[ "$line" =~ ArrayTaskId=([0-9]+)[[:space:]] ]] || continue
    task="${BASH_REMATCH[1]}"
    [[ "$line" =~ JobState=([A-Z_]+) ]] && state="${BASH_REMATCH[1]}" || state="?"
    [[ "$line" =~ ExitCode=([0-9:]+) ]] && code="${BASH_REMATCH[1]}" || code="?"
    [ "$state" = COMPLETED ] || failed+=("$task:$state:$code")
  done < <(scontrol -o show job "$array_job" 2>/dev/null || true)
  if [ ${#failed[@]} -eq 0 ]; then
    while IFS='|' read -r id state code; do
      [[ "$id" =~ _([0-9]+)$ ]] || continue
      [ "${state%% *}" = COMPLETED ] || failed+=("${BASH_REMATCH[1]}:${state%% *}:$code")
    done < <(sacct -n -X -P -j "$array_job" -o JobID,State,ExitCode 2>/dev/null || true)
  fi
  echo "${failed[*]+${failed[*]}}"
}

report_failed_tasks() {
  local failed entry task state code names="" logs_named=""
  failed="$(failed_tasks)"
  for entry in $failed; do
    IFS=: read -r task state code <<<"$entry"
    names+="${names:+, }$task ($state, exit code $code)"
    logs_named+=" $logs/eval-${array_job}_$task.log"
  done
  if [ -n "$names" ]; then
    echo "submit.sh: array job $array_job: task(s) failed: $names; logs:$logs_named" >&2
  else
    echo "submit.sh: array job $array_job: a task failed (Slurm no longer lists which); logs in $logs" >&2
  fi
}

# "STATE REASON" (or "STATE", per FORMAT) of the job's (or array's, with -r)
# entries that are still queued: squeue lists pending, running and completing
# jobs; terminal states are filtered out in case a Slurm lists them too
queued() {
  squeue -h "$@" 2>/dev/null | grep -v -E '^(COMPLETED|FAILED|CANCELLED|TIMEOUT|NODE_FAIL|PREEMPTED|OUT_OF_MEMORY|BOOT_FAIL|DEADLINE|SPECIAL_EXIT)( |$)'
}
# every task of the array has left the queue
array_done() { [ -z "$(queued -r --jobs="$array_job" -o '%T')" ]; }

last_status="" unknown=0
while :; do
  entry="$(queued --jobs="$merge_job" -o '%T %r' | head -n 1)" || entry=""
  state="" reason=""
  if [ -n "$entry" ]; then
    read -r state reason <<<"$entry"
  else
    # the merge has left the queue: how did it end?
    result="$(final_state "$merge_job")" || result=""
    state="${result%% *}"
    if [ "$state" = COMPLETED ]; then
      say "merge job $merge_job completed: merged run in $merged"
      exit 0
    elif [ -z "$state" ]; then
      # squeue and scontrol may both miss a beat of a busy controller: ask again
      unknown=$((unknown + 1))
      [ "$unknown" -lt 3 ] || fail "merge job $merge_job: no longer queued and its end is unknown (neither scontrol nor sacct knows it); see $logs"
    elif array_done; then
      # cancelled because its dependency failed (kill_invalid_depend), or failed itself
      [ -z "$(failed_tasks)" ] || report_failed_tasks
      fail "merge job $merge_job ended $result; see $logs/merge-$merge_job.log"
    fi
  fi
  if [ "$state" = PENDING ] && [ "$reason" = DependencyNeverSatisfied ] && array_done; then
    # afterok can no longer be met and the merge would stay pending forever:
    # name the failed tasks (once the others have ended), cancel the merge
    report_failed_tasks
    scancel "$merge_job" 2>/dev/null || true
    fail "merge job $merge_job cancelled: its dependency afterok:$array_job can never be satisfied (run the same submit.sh again to resume the failed shards)"
  fi
  # progress, printed when it changes: the array's tasks by state
  tasks="$(queued -r --jobs="$array_job" -o '%T' | sort | uniq -c |
    awk '{ printf "%s%d %s", sep, $1, tolower($2); sep = ", " }')" || tasks=""
  status="array job $array_job: ${tasks:-no task queued}; merge job $merge_job: ${state:-?}${reason:+ ($reason)}"
  [ "$status" = "$last_status" ] || say "$status"
  last_status="$status"
  sleep "$poll"
done
