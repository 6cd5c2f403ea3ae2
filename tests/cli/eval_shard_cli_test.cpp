// `stegnav eval --shard i/N` and `stegnav merge` end to end, and the Slurm
// scripts of scripts/slurm/ driven by stand-ins for `sbatch`, `squeue`,
// `scontrol` and `scancel`: on one generated house with two GOAT episodes, two
// shards merged must give the single run's lines and summary (everything but
// the clock). tests/system/slurm_cluster_test.sh runs the same scripts on a
// real one-node Slurm cluster. The frontier baseline runs
// here: the whole split took 17 s with it and 57 s with STEGNav and the
// offline reasoner (2-core machine, load 6), and each test runs the split
// twice (whole, then in two shards). STEGNav's shards were checked the same
// way by hand.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "stegnav/core/error.hpp"
#include "support/eval_runs.hpp"
#include "support/temp_dir.hpp"

namespace stegnav::test {
namespace {

// one house and two episodes, made once for the tests of this file
const std::string& shard_split_root() {
  static TempDir dir("stegnav-shard-cli");
  static bool made = false;
  if (!made) {
    make_tiny_split(dir.root());
    made = true;
  }
  return dir.root();
}

std::string shard_eval_command(const std::string& out, const std::string& extra = "") {
  const std::string root = shard_split_root();
  return "eval --config configs/default.json --scenes " + shell_quote(root + "/scenes") + " --episodes " +
         shell_quote(root + "/episodes") + " --out " + shell_quote(out) + " --threads 1 --agent frontier " + extra;
}

// the whole split in one run, once for the tests of this file
const std::string& single_run() {
  static const std::string out = shard_split_root() + "/single";
  static bool made = false;
  if (!made) {
    const CommandResult run = stegnav_in_source(shard_eval_command(out));
    INFO(run.stderr_text);
    REQUIRE(run.exit_code == 0);
    REQUIRE(read_jsonl(out + "/episodes.jsonl").size() == 2);
    made = true;
  }
  return out;
}

// the merged run equals the single run up to the clock: summary and lines
void check_equals_single_run(const std::string& merged) {
  const std::string single = single_run();
  CHECK(comparable_summary(merged) == comparable_summary(single));
  CHECK(lines_without_clock(merged + "/subtasks.jsonl") == lines_without_clock(single + "/subtasks.jsonl"));
  CHECK(lines_without_clock(merged + "/episodes.jsonl") == lines_without_clock(single + "/episodes.jsonl"));
  const nlohmann::json manifest = nlohmann::json::parse(read_text(merged + "/manifest.json"));
  CHECK(manifest.at("shard") == nlohmann::json({{"index", 0}, {"count", 1}}));
  CHECK(manifest.at("merged_from").size() == 2);
}

// Stand-ins for Slurm's client commands, enough for scripts/slurm/submit.sh.
// sbatch runs an --array=0-K script once per task with SLURM_ARRAY_TASK_ID
// set (one after the other, in --chdir, with the arguments after the script),
// a --dependency=afterok:ID script only when job ID completed (otherwise the
// job stays PENDING with reason DependencyNeverSatisfied, as in Slurm), writes
// --output (%A, %a, %j filled in), logs each call into $FAKE_SBATCH_LOG and
// prints the new job id (--parsable style). Job states live in
// $FAKE_SBATCH_STATE/<job>.state and <job>_<task>.state; squeue lists the
// pending jobs, scontrol -o show job prints them, scancel cancels.
constexpr const char* kFakeSbatch = R"sh(#!/usr/bin/env bash
set -u
state="$FAKE_SBATCH_STATE"
mkdir -p "$state"
job=$(( $(cat "$state/last" 2>/dev/null || echo 100) + 1 ))
echo "$job" > "$state/last"
echo "$job $*" >> "$FAKE_SBATCH_LOG"
array="" dependency="" output="slurm-%j.out" chdir="$PWD"
while [ $# -gt 0 ] && [[ "$1" == --* ]]; do
  case "$1" in
    --array=*) array="${1#--array=}" ;;
    --dependency=*) dependency="${1#--dependency=}" ;;
    --output=*) output="${1#--output=}" ;;
    --chdir=*) chdir="${1#--chdir=}" ;;
  esac
  shift
done
script="${1:-}"
[ -f "$script" ] || { echo "sbatch: no script" >&2; exit 1; }
shift
cd "$chdir" || exit 1
if [ -n "$dependency" ] && [ "$(cat "$state/${dependency#afterok:}.state")" != COMPLETED ]; then
  echo PENDING > "$state/$job.state"
  echo "$job"
  exit 0
fi
export SLURM_SUBMIT_DIR="$PWD" SLURM_JOB_ID="$job"
overall=COMPLETED
if [ -n "$array" ]; then
  for ((task = ${array%-*}; task <= ${array#*-}; ++task)); do
    log="${output//%A/$job}"; log="${log//%a/$task}"
    task_state=COMPLETED
    SLURM_ARRAY_JOB_ID="$job" SLURM_ARRAY_TASK_ID="$task" bash "$script" "$@" > "$log" 2>&1 || task_state=FAILED
    [ "$task_state" = COMPLETED ] || overall=FAILED
    echo "$task_state" > "$state/${job}_$task.state"
  done
else
  bash "$script" "$@" > "${output//%j/$job}" 2>&1 || overall=FAILED
fi
echo "$overall" > "$state/$job.state"
echo "$job"
)sh";

// squeue [-h] [-r] --jobs=ID -o FORMAT: a line for a pending job, none otherwise
constexpr const char* kFakeSqueue = R"sh(#!/usr/bin/env bash
job="" format="%i"
while [ $# -gt 0 ]; do
  case "$1" in --jobs=*) job="${1#--jobs=}" ;; -o) format="$2"; shift ;; esac
  shift
done
[ "$(cat "$FAKE_SBATCH_STATE/$job.state" 2>/dev/null)" = PENDING ] || exit 0
line="${format//%T/PENDING}"
line="${line//%r/DependencyNeverSatisfied}"
echo "${line//%i/$job}"
)sh";

// scontrol -o show job ID: one line per array task, or the job's own line
constexpr const char* kFakeScontrol = R"sh(#!/usr/bin/env bash
job="${*: -1}"
state="$FAKE_SBATCH_STATE"
line() { local code=0:0; [ "$2" = COMPLETED ] || code=1:0; echo "JobId=$job $1JobState=$2 Reason=None ExitCode=$code"; }
found=0
for file in "$state/${job}"_*.state; do
  [ -f "$file" ] || continue
  task="${file##*_}"
  line "ArrayJobId=$job ArrayTaskId=${task%.state} " "$(cat "$file")"
  found=1
done
[ $found = 1 ] && exit 0
[ -f "$state/$job.state" ] || { echo "slurm_load_jobs error: Invalid job id specified" >&2; exit 1; }
line "" "$(cat "$state/$job.state")"
)sh";

constexpr const char* kFakeScancel = R"sh(#!/usr/bin/env bash
echo "scancel $*" >> "$FAKE_SBATCH_LOG"
echo CANCELLED > "$FAKE_SBATCH_STATE/$1.state"
)sh";

// sacct: never needed when scontrol knows the jobs (and the real one, without
// a cluster, would retry for a minute)
constexpr const char* kFakeSacct = "#!/bin/sh\nexit 1\n";

void write_script(const std::string& path, const char* text) {
  std::ofstream(path) << text;
  std::filesystem::permissions(path, std::filesystem::perms::owner_all);
}

// the stand-ins in DIR/bin, put first on PATH by the returned environment
std::string fake_slurm(const TempDir& dir) {
  const std::string bin = dir.path("bin");
  std::filesystem::create_directories(bin);
  write_script(bin + "/sbatch", kFakeSbatch);
  write_script(bin + "/squeue", kFakeSqueue);
  write_script(bin + "/scontrol", kFakeScontrol);
  write_script(bin + "/scancel", kFakeScancel);
  write_script(bin + "/sacct", kFakeSacct);
  return "PATH=" + shell_quote(bin) + ":\"$PATH\" FAKE_SBATCH_STATE=" + shell_quote(dir.path("state")) +
         " FAKE_SBATCH_LOG=" + shell_quote(dir.path("sbatch.log")) + " STEGNAV=" + shell_quote(stegnav_binary());
}

std::string submit_script() { return shell_quote(source_dir() + "/scripts/slurm/submit.sh"); }

// submit.sh's split options for the split of this file, out into OUT
std::string split_options(const std::string& out) {
  return " --scenes " + shell_quote(shard_split_root() + "/scenes") + " --episodes " +
         shell_quote(shard_split_root() + "/episodes") + " --out " + shell_quote(out);
}

}  // namespace

TEST_CASE("eval shard cli: two shards hold each subtask once and merge into the single run", "[cli]") {
  const std::string single = single_run();
  const TempDir dir("stegnav-shard-out");
  std::map<SubtaskKey, int> shard_of;
  for (int shard = 0; shard < 2; ++shard) {
    const std::string out = dir.path("shard" + std::to_string(shard));
    const CommandResult run = stegnav_in_source(shard_eval_command(out, "--shard " + std::to_string(shard) + "/2"));
    INFO(run.stderr_text);
    REQUIRE(run.exit_code == 0);
    const nlohmann::json manifest = nlohmann::json::parse(read_text(out + "/manifest.json"));
    CHECK(manifest.at("shard") == nlohmann::json({{"index", shard}, {"count", 2}}));
    // two episodes over two shards: one each
    CHECK(read_jsonl(out + "/episodes.jsonl").size() == 1);
    for (const nlohmann::json& line : read_jsonl(out + "/subtasks.jsonl")) {
      const auto [it, fresh] = shard_of.emplace(subtask_key(line), shard);
      INFO("subtask " << line.at("index") << " of episode " << line.at("episode") << " in shards " << it->second
                      << " and " << shard);
      CHECK(fresh);
    }
  }
  // together the shards hold exactly the single run's subtasks
  std::set<SubtaskKey> single_keys;
  for (const nlohmann::json& line : read_jsonl(single + "/subtasks.jsonl")) single_keys.insert(subtask_key(line));
  std::set<SubtaskKey> shard_keys;
  for (const auto& [key, shard] : shard_of) shard_keys.insert(key);
  CHECK(shard_keys == single_keys);
  // every subtask of the split (checked so a smaller run is noticed)
  const int split_subtasks = tiny_split_subtasks(shard_split_root());
  CHECK(split_subtasks >= 10);
  CHECK(single_keys.size() == static_cast<size_t>(split_subtasks));

  const CommandResult merged = stegnav_in_source("merge " + shell_quote(dir.path("shard0")) + " " +
                                                 shell_quote(dir.path("shard1")) + " --out " +
                                                 shell_quote(dir.path("merged")));
  INFO(merged.stderr_text);
  REQUIRE(merged.exit_code == 0);
  CHECK_THAT(merged.stdout_text, Catch::Contains("merged 2 shard(s) of 2"));
  CHECK_THAT(merged.stdout_text, Catch::Contains(cat("2 episodes, ", split_subtasks, " subtasks")));
  check_equals_single_run(dir.path("merged"));

  // one shard alone merges too, and says which shard is missing
  const CommandResult half = stegnav_in_source("merge " + shell_quote(dir.path("shard1")) + " --out " +
                                               shell_quote(dir.path("half")));
  INFO(half.stderr_text);
  REQUIRE(half.exit_code == 0);
  CHECK_THAT(half.stdout_text, Catch::Contains("missing shards: 0/2"));
  CHECK(read_jsonl(dir.path("half/subtasks.jsonl")).size() == read_jsonl(dir.path("shard1/subtasks.jsonl")).size());
}

TEST_CASE("eval shard cli: scripts/slurm/submit.sh with stand-in Slurm commands runs the array, then the merge",
          "[cli]") {
  const std::string single = single_run();
  const TempDir dir("stegnav-slurm");
  const std::string environment = fake_slurm(dir);
  const std::string out = dir.path("run");
  const CommandResult submit =
      run_command(environment + " bash " + submit_script() + split_options(out) +
                  " --shards 2 --threads 1 --sbatch --partition=test --wait --poll 1 -- --agent frontier");
  INFO(submit.stdout_text << submit.stderr_text << read_text(dir.path("sbatch.log")));
  REQUIRE(submit.exit_code == 0);
  CHECK_THAT(submit.stdout_text, Catch::Contains("array job 101 (2 shards into " + out + "/shard-*of2)"));
  CHECK_THAT(submit.stdout_text, Catch::Contains("merge job 102 into " + out + "/merged"));
  CHECK_THAT(submit.stdout_text, Catch::Contains("merge job 102 completed"));

  // the array of two tasks in the source tree first, then the merge after it;
  // --sbatch options reach both, the options after -- reach stegnav eval
  const std::string calls = read_text(dir.path("sbatch.log"));
  const std::string script_dir = source_dir() + "/scripts/slurm/";
  CHECK_THAT(calls, Catch::Contains("101 --parsable --chdir=" + source_dir() + " --array=0-1 --cpus-per-task=1"));
  CHECK_THAT(calls, Catch::Contains("102 --parsable --chdir=" + source_dir() + " --dependency=afterok:101"));
  CHECK_THAT(calls, Catch::Contains("--partition=test " + script_dir + "eval_array.sbatch " + stegnav_binary() + " " +
                                    out + " 2 --config " + source_dir() + "/configs/default.json --scenes "));
  CHECK_THAT(calls, Catch::Contains(" --threads 1 --agent frontier\n"));
  CHECK_THAT(calls, Catch::Contains("--partition=test " + script_dir + "merge.sbatch " + stegnav_binary() + " " +
                                    out + " 2\n"));
  for (int shard = 0; shard < 2; ++shard) {
    const std::string shard_dir = out + "/shard-" + std::to_string(shard) + "of2";
    const nlohmann::json manifest = nlohmann::json::parse(read_text(shard_dir + "/manifest.json"));
    CHECK(manifest.at("shard") == nlohmann::json({{"index", shard}, {"count", 2}}));
    CHECK(manifest.at("agent") == "frontier");  // the options after -- reached stegnav eval
    CHECK(std::filesystem::exists(out + "/slurm-logs/eval-101_" + std::to_string(shard) + ".log"));
  }
  CHECK(std::filesystem::exists(out + "/slurm-logs/merge-102.log"));
  check_equals_single_run(out + "/merged");

  // a task run again finds its folder and resumes it: nothing is run twice
  const auto task = [&](int index) {
    return "cd " + shell_quote(source_dir()) + " && SLURM_ARRAY_TASK_ID=" + std::to_string(index) + " bash " +
           shell_quote(script_dir + "eval_array.sbatch") + " " + shell_quote(stegnav_binary()) + " " +
           shell_quote(out) + " 2 --config configs/default.json --scenes " + shell_quote(shard_split_root() + "/scenes") +
           " --episodes " + shell_quote(shard_split_root() + "/episodes") + " --threads 1 --agent frontier";
  };
  const std::vector<std::string> before = lines_without_clock(out + "/shard-0of2/subtasks.jsonl");
  const CommandResult again = run_command(task(0));
  INFO(again.stderr_text);
  REQUIRE(again.exit_code == 0);
  CHECK_THAT(again.stderr_text, Catch::Contains("--resume"));
  CHECK(lines_without_clock(out + "/shard-0of2/subtasks.jsonl") == before);

  // a task outside the array is refused with one line
  const CommandResult outside = run_command(task(2));
  CHECK(outside.exit_code == 1);
  CHECK_THAT(outside.stderr_text, Catch::Contains("array task 2 is not below N=2"));

  // a merged run is not overwritten: submitting into the same --out again is refused
  const CommandResult twice = run_command(environment + " bash " + submit_script() + split_options(out) + " --shards 2");
  CHECK(twice.exit_code == 2);
  CHECK_THAT(twice.stderr_text, Catch::Contains("already holds a merged run"));
}

TEST_CASE("eval shard cli: submit.sh --wait names a failed array task and cancels the pending merge", "[cli]") {
  const TempDir dir("stegnav-slurm-fail");
  const std::string environment = fake_slurm(dir);
  const std::string out = dir.path("run");
  // shard 1 cannot start: its folder holds a manifest that does not parse
  std::filesystem::create_directories(out + "/shard-1of2");
  std::ofstream(out + "/shard-1of2/manifest.json") << "not a manifest\n";
  const CommandResult submit = run_command(environment + " bash " + submit_script() + split_options(out) +
                                           " --shards 2 --threads 1 --wait --poll 1 -- --agent frontier");
  INFO(submit.stdout_text << submit.stderr_text << read_text(dir.path("sbatch.log")));
  CHECK(submit.exit_code == 1);
  CHECK_THAT(submit.stderr_text, Catch::Contains("array job 101: task(s) failed: 1 (FAILED, exit code 1:0); logs: " +
                                                 out + "/slurm-logs/eval-101_1.log\n"));
  CHECK_THAT(submit.stderr_text, Catch::Contains("merge job 102 cancelled"));
  CHECK_THAT(read_text(dir.path("sbatch.log")), Catch::Contains("scancel 102"));
  CHECK(std::filesystem::exists(out + "/shard-0of2/summary.json"));  // the other shard ran
  CHECK_FALSE(std::filesystem::exists(out + "/merged"));
}

TEST_CASE("eval shard cli: submit.sh refuses bad arguments with one line and exit code 2", "[cli]") {
  const TempDir dir("stegnav-slurm-args");
  const std::string environment = fake_slurm(dir);
  const std::string split = split_options(dir.path("run"));
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"", "--scenes is required"},
      {split, "--shards is required"},
      {split + " --shards 0", "--shards 0: must be a positive integer"},
      {split + " --shards two", "--shards two: must be a positive integer"},
      {split + " --shards 2 --threads 0", "--threads 0: must be a positive integer"},
      {split + " --shards 2 --bogus", "unknown argument '--bogus'"},
      {split + " --shards=2", "--shards=2: write the value as a separate argument"},
      {split + " --shards", "--shards needs a value"},
      {" --scenes /nonexistent/scenes --episodes /tmp --out " + shell_quote(dir.path("run")) + " --shards 2",
       "--scenes /nonexistent/scenes: no such folder"},
  };
  for (const auto& [arguments, message] : cases) {
    const CommandResult submit = run_command(environment + " bash " + submit_script() + arguments);
    INFO("submit.sh" << arguments << "\n" << submit.stdout_text << submit.stderr_text);
    CHECK(submit.exit_code == 2);
    CHECK_THAT(submit.stderr_text, Catch::StartsWith("submit.sh: ") && Catch::Contains(message));
    CHECK(std::count(submit.stderr_text.begin(), submit.stderr_text.end(), '\n') == 1);
  }
  CHECK_FALSE(std::filesystem::exists(dir.path("sbatch.log")));  // nothing was submitted
}

}  // namespace stegnav::test
