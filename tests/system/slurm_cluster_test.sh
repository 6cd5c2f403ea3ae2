#!/usr/bin/env bash
# A one-node Slurm cluster started by the test itself, and scripts/slurm/submit.sh
# run on it for real:
#
#   slurm_cluster_test.sh STEGNAV SOURCE_DIR
#
# 1. makes a tiny split (one generated house, two GOAT episodes, 12 subtasks with gcc)
#    and evaluates it in one process (`stegnav eval --agent frontier`: the
#    frontier baseline, fast and without a VLM);
# 2. starts munged (own socket and key), slurmctld -D and slurmd -D, all under
#    a temporary folder, for this host only (slurm.conf: SlurmctldHost =
#    `hostname -s`, cons_tres/CR_Core, proctrack/linuxproc and task/none as a
#    container has no cgroups, the NodeName line of `slurmd -C`, one partition,
#    free ports), and points the client commands at it with SLURM_CONF;
# 3. `submit.sh --shards 2 --wait -- --agent frontier`: a job array of two
#    shards and the merge after it; the merged summary.json (and lines) must
#    equal the single run's but for the clock;
# 4. a second submission in which shard 1 cannot run (its folder holds a
#    corrupt manifest): submit.sh --wait must exit 1 naming task 1, and the
#    merge, pending with DependencyNeverSatisfied, must have been cancelled;
# 5. the cause removed, the same submission again: task 0 resumes its
#    finished shard, task 1 runs, the merge equals the single run.
#
# Exit 0: passed; 77: skipped (Slurm or munge not installed and cannot be);
# anything else: failed, with the reason and the daemons' logs printed. A trap
# stops the daemons and removes the temporary folder on every exit path.
set -uo pipefail

SKIP=77
stegnav="${1:?usage: slurm_cluster_test.sh STEGNAV SOURCE_DIR}"
source_dir="${2:?usage: slurm_cluster_test.sh STEGNAV SOURCE_DIR}"
started_at=$SECONDS
say() { echo "slurm_cluster_test: $*"; }
elapsed() { echo "$((SECONDS - started_at)) s"; }

# ---- the one allowed skip: the packages are absent and cannot be installed
commands=(munged slurmctld slurmd sbatch squeue scontrol scancel sinfo)
missing_commands() {
  local c missing=()
  for c in "${commands[@]}"; do
    command -v "$c" >/dev/null 2>&1 || [ -x "/usr/sbin/$c" ] || missing+=("$c")
  done
  echo "${missing[*]+${missing[*]}}"
}
export PATH="$PATH:/usr/sbin:/sbin"
if [ -n "$(missing_commands)" ]; then
  say "missing $(missing_commands): installing Debian's slurm-wlm and munge (scripts/deps.sh slurm)"
  "$source_dir/scripts/deps.sh" slurm >&2 || true
  if [ -n "$(missing_commands)" ]; then
    say "SKIPPED: Slurm is not installed and could not be (missing: $(missing_commands)); install slurm-wlm and munge (scripts/deps.sh slurm) to run this test"
    exit $SKIP
  fi
fi
[ -x "$stegnav" ] || { say "FAILED: $stegnav: no stegnav binary"; exit 1; }
python="$(command -v /usr/bin/python3 python3 | head -n 1)"
[ -n "$python" ] || { say "FAILED: python3 is needed to compare the summaries"; exit 1; }

# ---- the temporary folder, the daemons and the trap that ends them
tmp="$(mktemp -d /tmp/stegnav-slurm.XXXXXX)"
chmod 755 "$tmp"
munge_dir="$tmp/munge" slurm_dir="$tmp/slurm"
mkdir -p "$munge_dir" "$slurm_dir"/{state,spool,log,run}
chmod 755 "$munge_dir"  # munged wants the socket folder searchable by all
daemon_pids=() daemon_names=() single_pid=""

print_logs() {
  local name out log
  # a daemon in the foreground logs to stderr (*.out) and to its log file; print one
  for name in "$munge_dir/munged" "$slurm_dir/log/slurmctld" "$slurm_dir/log/slurmd"; do
    out="$name.out"
    [ -s "$out" ] || out="$name.log"
    [ -s "$out" ] || continue
    echo "----- $out (last 40 lines)"
    tail -n 40 "$out"
  done
  for log in "$tmp"/runs/*/slurm-logs/*.log; do
    [ -s "$log" ] || continue
    echo "----- $log (last 40 lines)"
    tail -n 40 "$log"
  done
}
fail() {
  say "FAILED after $(elapsed): $*"
  print_logs
  exit 1
}
stop_all() {
  local rc=$? i pid
  trap - EXIT INT TERM
  # the single-process eval, when a failure came before it ended
  if [ -n "$single_pid" ] && kill -0 "$single_pid" 2>/dev/null; then
    kill -TERM "$single_pid" 2>/dev/null
    wait "$single_pid" 2>/dev/null
  fi
  if [ ${#daemon_pids[@]} -gt 0 ]; then
    # cancel what is still queued, so slurmd ends its job steps before it goes
    if [ -n "${SLURM_CONF:-}" ] && kill -0 "${daemon_pids[1]:-0}" 2>/dev/null; then
      local jobs=()
      read -r -a jobs <<<"$(squeue -h -o %i 2>/dev/null | tr '\n' ' ')"
      [ ${#jobs[@]} -eq 0 ] || scancel --quiet --full "${jobs[@]}" 2>/dev/null || true
      for _ in $(seq 1 20); do [ -z "$(squeue -h -o %i 2>/dev/null)" ] && break; sleep 0.5; done
    fi
    # slurmd, slurmctld, munged: the processes this test started, by id
    for ((i = ${#daemon_pids[@]} - 1; i >= 0; --i)); do
      pid="${daemon_pids[i]}"
      kill -TERM "$pid" 2>/dev/null || continue
      for _ in $(seq 1 20); do kill -0 "$pid" 2>/dev/null || break; sleep 0.25; done
      kill -KILL "$pid" 2>/dev/null && say "${daemon_names[i]} (pid $pid) did not stop on TERM: killed"
      wait "$pid" 2>/dev/null
    done
  fi
  rm -rf "$tmp"
  exit "$rc"
}
trap stop_all EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

# runs DAEMON ARGS... in the background, logging to LOG (first argument)
start_daemon() {
  local log="$1" name="$2"
  shift 2
  "$@" >>"$log" 2>&1 &
  daemon_pids+=($!) daemon_names+=("$name")
}
# wait_for SECONDS WHAT COMMAND...: runs COMMAND every 0.5 s until it succeeds;
# fails (naming WHAT) after SECONDS or when a daemon has exited
wait_for() {
  local seconds="$1" what="$2" deadline=$((SECONDS + $1))
  shift 2
  until "$@"; do
    local i
    for i in "${!daemon_pids[@]}"; do
      kill -0 "${daemon_pids[i]}" 2>/dev/null || fail "${daemon_names[i]} exited while waiting for $what"
    done
    [ $SECONDS -lt $deadline ] || fail "$what: not within $seconds s"
    sleep 0.5
  done
}
free_port() {
  "$python" -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'
}

# ---- 1. the split and the single-process run
split="$tmp/split"
cd "$source_dir" || fail "$source_dir: no such folder"
"$stegnav" gen-scenes --out "$split" --count 1 --seed 11 --min-rooms 3 --max-rooms 4 >"$tmp/gen.log" 2>&1 ||
  { cat "$tmp/gen.log"; fail "stegnav gen-scenes"; }
"$stegnav" gen-episodes --scenes "$split/scenes/val" --out "$split/episodes" --kind goat --episodes-per-scene 2 \
  --seed 3 >>"$tmp/gen.log" 2>&1 || { cat "$tmp/gen.log"; fail "stegnav gen-episodes"; }
say "split generated ($(elapsed))"
eval_options=(--agent frontier)
single="$tmp/single"
# the single run goes on while the cluster starts
"$stegnav" eval --config configs/default.json --scenes "$split/scenes" --episodes "$split/episodes" \
  --out "$single" --threads 1 "${eval_options[@]}" >"$tmp/single.log" 2>&1 &
single_pid=$!

# ---- 2. munge and the one-node cluster
host="$(hostname -s)"
munge_socket="$munge_dir/munge.socket.2"
if command -v mungekey >/dev/null 2>&1 || [ -x /usr/sbin/mungekey ]; then
  mungekey --create --keyfile="$munge_dir/munge.key" --force >/dev/null 2>&1 ||
    dd if=/dev/urandom of="$munge_dir/munge.key" bs=1024 count=1 status=none
else
  dd if=/dev/urandom of="$munge_dir/munge.key" bs=1024 count=1 status=none
fi
chmod 400 "$munge_dir/munge.key"
munge_started=$SECONDS
munged_options=(--foreground --socket="$munge_socket" --key-file="$munge_dir/munge.key"
  --pid-file="$munge_dir/munged.pid" --seed-file="$munge_dir/munged.seed" --log-file="$munge_dir/munged.log")
# --force: as root munged would refuse (it would rather run as munge), and it
# distrusts a socket under the world-writable /tmp
munged_options+=(--force)
start_daemon "$munge_dir/munged.out" munged munged "${munged_options[@]}"
wait_for 20 "munged's socket $munge_socket" test -S "$munge_socket"
if command -v munge >/dev/null 2>&1 && command -v unmunge >/dev/null 2>&1; then
  munge --socket="$munge_socket" -n | unmunge --socket="$munge_socket" >/dev/null 2>&1 ||
    fail "munge cannot encode and decode a credential on $munge_socket"
fi

user="$(id -un)"
node_line="$(slurmd -C 2>/dev/null | grep '^NodeName=')" || fail "slurmd -C printed no NodeName line"
# the controller and the node on this host: address by loopback
node_line="${node_line/NodeName=$host /NodeName=$host NodeAddr=127.0.0.1 }"
ctld_port="$(free_port)" slurmd_port="$(free_port)"
[ "$ctld_port" != "$slurmd_port" ] || slurmd_port="$(free_port)"
export SLURM_CONF="$slurm_dir/slurm.conf"
cat >"$SLURM_CONF" <<EOF
# a one-node test cluster (tests/system/slurm_cluster_test.sh)
ClusterName=stegnavtest
SlurmctldHost=$host(127.0.0.1)
SlurmUser=$user
SlurmdUser=$user
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$munge_socket
StateSaveLocation=$slurm_dir/state
SlurmdSpoolDir=$slurm_dir/spool/slurmd-%n
SlurmctldPidFile=$slurm_dir/run/slurmctld.pid
SlurmdPidFile=$slurm_dir/run/slurmd.pid
SlurmctldLogFile=$slurm_dir/log/slurmctld.log
SlurmdLogFile=$slurm_dir/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
ReturnToService=2
MailProg=/bin/true
SlurmctldTimeout=30
SlurmdTimeout=30
MinJobAge=600
$node_line State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
slurm_started=$SECONDS
start_daemon "$slurm_dir/log/slurmctld.out" slurmctld slurmctld -D -i -f "$SLURM_CONF"
controller_up() { scontrol ping 2>/dev/null | grep -q "is UP"; }
node_idle() { [ "$(sinfo -h -n "$host" -o %t 2>/dev/null)" = idle ]; }
wait_for 30 "slurmctld answering (scontrol ping)" controller_up
start_daemon "$slurm_dir/log/slurmd.out" slurmd slurmd -D -f "$SLURM_CONF" -N "$host"
wait_for 60 "node $host idle (sinfo)" node_idle
say "cluster up: munged in $((slurm_started - munge_started)) s, slurmctld and slurmd in $((SECONDS - slurm_started)) s (node: $node_line)"

# ---- 3. the split through Slurm: array of two shards, then the merge
wait "$single_pid" || { cat "$tmp/single.log"; fail "the single-process stegnav eval failed"; }
say "single-process eval done ($(elapsed))"
# submit_split SECONDS OUT: the split through submit.sh --wait into OUT, ended
# by `timeout` after SECONDS (exit 124)
submit_split() {
  STEGNAV="$stegnav" timeout "$1" bash "$source_dir/scripts/slurm/submit.sh" --scenes "$split/scenes" \
    --episodes "$split/episodes" --out "$2" --shards "$shards" --threads 1 --wait --poll 1 \
    -- "${eval_options[@]}"
}
runs="$tmp/runs"
shards=2
submit_started=$SECONDS
submit_split 300 "$runs/ok" >"$tmp/submit.log" 2>&1
rc=$?
cat "$tmp/submit.log"
[ $rc -ne 124 ] || fail "submit.sh --wait: the array and the merge did not end within 300 s"
[ $rc -eq 0 ] || fail "submit.sh --wait exited $rc"
say "array of $shards shards and merge through Slurm in $((SECONDS - submit_started)) s"
array_job="$(sed -n 's/.*array job \([0-9][0-9]*\) (.*/\1/p' "$tmp/submit.log" | head -n 1)"
[ -n "$array_job" ] || fail "submit.sh did not print the array job id"
for ((i = 0; i < shards; ++i)); do
  log="$runs/ok/slurm-logs/eval-${array_job}_$i.log"
  grep -q "shard $i/$shards on " "$log" 2>/dev/null || fail "$log: task $i did not log its shard"
  state="$(scontrol -o show job "${array_job}_$i" 2>/dev/null | grep -o 'JobState=[A-Z]*')"
  [ "$state" = JobState=COMPLETED ] || fail "array task ${array_job}_$i: ${state:-unknown to scontrol}"
done

# compare_with_single MERGED: summary.json and the lines equal the single run's but for the clock
compare_with_single() {
  "$python" - "$single" "$1" "$shards" "$split/episodes" <<'EOF' || fail "$1 differs from the single run $single"
import glob, gzip, json, sys

single, merged, shards, episodes = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4]

def summary(run):
    with open(run + "/summary.json") as f:
        s = json.load(f)
    s.pop("wall_seconds"), s.pop("timing")  # the clock: all that may differ
    return s

def lines(path):
    out = []
    with open(path) as f:
        for line in f:
            if line.strip():
                record = json.loads(line)
                record.pop("wall_seconds")
                out.append(json.dumps(record, sort_keys=True))
    return sorted(out)

ok = True
a, b = summary(single), summary(merged)
if a != b:
    ok = False
    for key in sorted(set(a) | set(b)):
        if a.get(key) != b.get(key):
            print(f"summary.json {key}: single {json.dumps(a.get(key))} merged {json.dumps(b.get(key))}")
for name in ("subtasks.jsonl", "episodes.jsonl"):
    if lines(single + "/" + name) != lines(merged + "/" + name):
        ok = False
        print(f"{name}: the lines differ")
with open(merged + "/manifest.json") as f:
    manifest = json.load(f)
if manifest["shard"] != {"index": 0, "count": 1} or len(manifest["merged_from"]) != shards:
    ok = False
    print(f"manifest.json: shard {manifest['shard']}, merged from {len(manifest['merged_from'])} shard(s)")
# every episode and subtask of the split (how many the generator writes
# depends on the compiler's floating point: 12 subtasks with gcc, 17 with clang)
split_episodes = split_subtasks = 0
for path in glob.glob(episodes + "/content/*.json.gz"):
    with gzip.open(path, "rt") as f:
        for episode in json.load(f)["episodes"]:
            split_episodes += 1
            split_subtasks += len(episode["tasks"])
if a["subtasks"] != split_subtasks or a["episodes"] != split_episodes or split_episodes != 2:
    ok = False
    print(f"the run has {a['episodes']} episodes, {a['subtasks']} subtasks; the split {split_episodes} and {split_subtasks}")
if ok:
    print(f"merged summary equals the single run's: {a['episodes']} episodes, {a['subtasks']} subtasks, "
          f"SR {a['success_rate']:.3f}, SPL {a['spl']:.3f}")
sys.exit(0 if ok else 1)
EOF
}
compare_with_single "$runs/ok/merged"

# ---- 4. a failing task: submit.sh --wait names it and cancels the merge
bad="$runs/bad"
mkdir -p "$bad/shard-1of$shards"
cp -r "$runs/ok/shard-0of$shards" "$bad/"           # task 0 resumes a finished shard
echo "not a manifest" >"$bad/shard-1of$shards/manifest.json"  # task 1 fails to resume
submit_split 180 "$bad" >"$tmp/submit-bad.log" 2>&1
rc=$?
cat "$tmp/submit-bad.log"
[ $rc -ne 124 ] || fail "submit.sh --wait with a failing task did not end within 180 s"
[ $rc -eq 1 ] || fail "submit.sh --wait with a failing task exited $rc, expected 1"
grep -q "task(s) failed: 1 (FAILED, exit code 1:0); logs: $bad/slurm-logs/eval-[0-9]*_1.log\$" "$tmp/submit-bad.log" ||
  fail "submit.sh did not name failed task 1 (alone) and its log"
merge_job="$(sed -n 's/.*merge job \([0-9][0-9]*\) into.*/\1/p' "$tmp/submit-bad.log" | head -n 1)"
[ -n "$merge_job" ] || fail "submit.sh did not print the merge job id"
state="$(scontrol -o show job "$merge_job" 2>/dev/null | grep -o 'JobState=[A-Z]*')"
[ "$state" = JobState=CANCELLED ] || fail "merge job $merge_job after the failure: ${state:-unknown}, expected CANCELLED"
grep -q "merge job $merge_job cancelled: its dependency afterok:" "$tmp/submit-bad.log" ||
  fail "submit.sh did not report cancelling merge job $merge_job"
[ ! -e "$bad/merged" ] || fail "$bad/merged exists: the merge ran despite the failed task"

# ---- 5. the cause fixed, the same command again: task 0 resumes, task 1 runs, the merge follows
rm -r "$bad/shard-1of$shards"
submit_split 180 "$bad" >"$tmp/submit-again.log" 2>&1
rc=$?
cat "$tmp/submit-again.log"
[ $rc -eq 0 ] || fail "submit.sh --wait after fixing the failed task exited $rc"
again_job="$(sed -n 's/.*array job \([0-9][0-9]*\) (.*/\1/p' "$tmp/submit-again.log" | head -n 1)"
grep -q -- "--resume" "$bad/slurm-logs/eval-${again_job}_0.log" 2>/dev/null || fail "task 0 did not resume its finished shard"
compare_with_single "$bad/merged"

say "PASSED in $(elapsed)"
