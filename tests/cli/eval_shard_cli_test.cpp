// `stegnav eval --shard i/N` and `stegnav merge` end to end, and the Slurm
// scripts of scripts/slurm/ driven by a stand-in `sbatch`: on one generated
// house with two GOAT episodes, two shards merged must give the single run's
// lines and summary (everything but the clock). The frontier baseline runs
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
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

namespace stegnav::test {
namespace {

// runs the binary from the source tree (configs/ is found there)
CommandResult stegnav_in_source(const std::string& arguments) {
  return run_command("cd " + shell_quote(source_dir()) + " && " + shell_quote(stegnav_binary()) + " " + arguments);
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<nlohmann::json> jsonl(const std::string& path) {
  std::vector<nlohmann::json> lines;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty()) lines.push_back(nlohmann::json::parse(line));
  }
  return lines;
}

// a results file's lines without their clock field, sorted (the order lines
// are written in depends on the threads; their content must not)
std::vector<std::string> lines_without_clock(const std::string& path) {
  std::vector<std::string> lines;
  for (nlohmann::json line : jsonl(path)) {
    line.erase("wall_seconds");
    lines.push_back(line.dump());
  }
  std::sort(lines.begin(), lines.end());
  return lines;
}

// summary.json without the two clock fields (as comparable_summary() does)
nlohmann::json comparable_summary(const std::string& run_dir) {
  nlohmann::json summary = nlohmann::json::parse(read_text(run_dir + "/summary.json"));
  summary.erase("wall_seconds");
  summary.erase("timing");
  return summary;
}

using SubtaskKey = std::tuple<std::string, std::string, int>;  // scene, episode, index

SubtaskKey key_of(const nlohmann::json& line) {
  return {line.at("scene").get<std::string>(), line.at("episode").get<std::string>(), line.at("index").get<int>()};
}

// one house and two episodes, made once for the tests of this file
const std::string& split_root() {
  static TempDir dir("stegnav-shard-cli");
  static bool made = false;
  if (!made) {
    const std::string root = dir.root();
    const CommandResult scenes = stegnav_in_source("gen-scenes --out " + shell_quote(root) +
                                                   " --count 1 --seed 11 --min-rooms 3 --max-rooms 4");
    INFO(scenes.stderr_text);
    REQUIRE(scenes.exit_code == 0);
    const CommandResult episodes = stegnav_in_source("gen-episodes --scenes " + shell_quote(root + "/scenes/val") +
                                                     " --out " + shell_quote(root + "/episodes") +
                                                     " --kind goat --episodes-per-scene 2 --seed 3");
    INFO(episodes.stderr_text);
    REQUIRE(episodes.exit_code == 0);
    made = true;
  }
  return dir.root();
}

std::string eval_command(const std::string& out, const std::string& extra = "") {
  const std::string root = split_root();
  return "eval --config configs/default.json --scenes " + shell_quote(root + "/scenes") + " --episodes " +
         shell_quote(root + "/episodes") + " --out " + shell_quote(out) + " --threads 1 --agent frontier " + extra;
}

// the whole split in one run, once for the tests of this file
const std::string& single_run() {
  static const std::string out = split_root() + "/single";
  static bool made = false;
  if (!made) {
    const CommandResult run = stegnav_in_source(eval_command(out));
    INFO(run.stderr_text);
    REQUIRE(run.exit_code == 0);
    REQUIRE(jsonl(out + "/episodes.jsonl").size() == 2);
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

// A stand-in for Slurm's sbatch, enough for scripts/slurm/submit.sh: it runs
// an --array=0-K script once per task with SLURM_ARRAY_TASK_ID set (one after
// the other), a --dependency=afterok:ID script only when job ID succeeded,
// writes --output (%A, %a, %j filled in), logs each call's options into
// $FAKE_SBATCH_LOG and prints the new job id (--parsable style).
constexpr const char* kFakeSbatch = R"sh(#!/usr/bin/env bash
set -u
state="$FAKE_SBATCH_STATE"
mkdir -p "$state"
job=$(( $(cat "$state/last" 2>/dev/null || echo 100) + 1 ))
echo "$job" > "$state/last"
array="" dependency="" output="slurm-%j.out" script=""
for arg in "$@"; do
  case "$arg" in
    --array=*) array="${arg#--array=}" ;;
    --dependency=*) dependency="${arg#--dependency=}" ;;
    --output=*) output="${arg#--output=}" ;;
    --*) ;;
    *) script="$arg" ;;
  esac
done
echo "$job $*" >> "$FAKE_SBATCH_LOG"
[ -f "$script" ] || { echo "sbatch: no script" >&2; exit 1; }
if [ -n "$dependency" ]; then
  after="${dependency#afterok:}"
  [ "$(cat "$state/$after.rc")" = 0 ] || { echo "sbatch: dependency $dependency never satisfied" >&2; exit 1; }
fi
export SLURM_SUBMIT_DIR="$PWD" SLURM_JOB_ID="$job"
rc=0
if [ -n "$array" ]; then
  for ((task = ${array%-*}; task <= ${array#*-}; ++task)); do
    log="${output//%A/$job}"; log="${log//%a/$task}"
    SLURM_ARRAY_JOB_ID="$job" SLURM_ARRAY_TASK_ID="$task" bash "$script" > "$log" 2>&1 || rc=1
  done
else
  bash "$script" > "${output//%j/$job}" 2>&1 || rc=1
fi
echo "$rc" > "$state/$job.rc"
echo "$job"
)sh";

}  // namespace

TEST_CASE("eval shard cli: two shards hold each subtask once and merge into the single run", "[cli]") {
  const std::string single = single_run();
  const TempDir dir("stegnav-shard-out");
  std::map<SubtaskKey, int> shard_of;
  for (int shard = 0; shard < 2; ++shard) {
    const std::string out = dir.path("shard" + std::to_string(shard));
    const CommandResult run = stegnav_in_source(eval_command(out, "--shard " + std::to_string(shard) + "/2"));
    INFO(run.stderr_text);
    REQUIRE(run.exit_code == 0);
    const nlohmann::json manifest = nlohmann::json::parse(read_text(out + "/manifest.json"));
    CHECK(manifest.at("shard") == nlohmann::json({{"index", shard}, {"count", 2}}));
    // two episodes over two shards: one each
    CHECK(jsonl(out + "/episodes.jsonl").size() == 1);
    for (const nlohmann::json& line : jsonl(out + "/subtasks.jsonl")) {
      const auto [it, fresh] = shard_of.emplace(key_of(line), shard);
      INFO("subtask " << line.at("index") << " of episode " << line.at("episode") << " in shards " << it->second
                      << " and " << shard);
      CHECK(fresh);
    }
  }
  // together the shards hold exactly the single run's subtasks
  std::set<SubtaskKey> single_keys;
  for (const nlohmann::json& line : jsonl(single + "/subtasks.jsonl")) single_keys.insert(key_of(line));
  std::set<SubtaskKey> shard_keys;
  for (const auto& [key, shard] : shard_of) shard_keys.insert(key);
  CHECK(shard_keys == single_keys);
  CHECK(single_keys.size() == 12);  // the split: 7 + 5 subtasks (checked so a smaller split is noticed)

  const CommandResult merged = stegnav_in_source("merge " + shell_quote(dir.path("shard0")) + " " +
                                                 shell_quote(dir.path("shard1")) + " --out " +
                                                 shell_quote(dir.path("merged")));
  INFO(merged.stderr_text);
  REQUIRE(merged.exit_code == 0);
  CHECK_THAT(merged.stdout_text, Catch::Contains("merged 2 shard(s) of 2"));
  CHECK_THAT(merged.stdout_text, Catch::Contains("2 episodes, 12 subtasks"));
  check_equals_single_run(dir.path("merged"));

  // one shard alone merges too, and says which shard is missing
  const CommandResult half = stegnav_in_source("merge " + shell_quote(dir.path("shard1")) + " --out " +
                                               shell_quote(dir.path("half")));
  INFO(half.stderr_text);
  REQUIRE(half.exit_code == 0);
  CHECK_THAT(half.stdout_text, Catch::Contains("missing shards: 0/2"));
  CHECK(jsonl(dir.path("half/subtasks.jsonl")).size() == jsonl(dir.path("shard1/subtasks.jsonl")).size());
}

TEST_CASE("eval shard cli: scripts/slurm/submit.sh with a stand-in sbatch runs the array, then the merge", "[cli]") {
  const std::string single = single_run();
  const TempDir dir("stegnav-slurm");
  const std::string bin = dir.path("bin");
  std::filesystem::create_directories(bin);
  std::ofstream(bin + "/sbatch") << kFakeSbatch;
  std::filesystem::permissions(bin + "/sbatch", std::filesystem::perms::owner_all);
  const std::string out = dir.path("run");
  const std::string environment =
      "PATH=" + shell_quote(bin) + ":\"$PATH\" FAKE_SBATCH_STATE=" + shell_quote(dir.path("state")) +
      " FAKE_SBATCH_LOG=" + shell_quote(dir.path("sbatch.log")) + " SCENES=" + shell_quote(split_root() + "/scenes") +
      " EPISODES=" + shell_quote(split_root() + "/episodes") + " OUT=" + shell_quote(out) +
      " SHARDS=2 THREADS=1 EVAL_ARGS='--agent frontier' STEGNAV_BIN=" + shell_quote(stegnav_binary());
  const CommandResult submit =
      run_command(environment + " bash " + shell_quote(source_dir() + "/scripts/slurm/submit.sh") + " --partition=test");
  INFO(submit.stdout_text << submit.stderr_text << read_text(dir.path("sbatch.log")));
  REQUIRE(submit.exit_code == 0);
  CHECK_THAT(submit.stdout_text, Catch::Contains("array job 101"));
  CHECK_THAT(submit.stdout_text, Catch::Contains("merge job 102"));

  // the array of two tasks first, then the merge after it; extra options reach both
  const std::string calls = read_text(dir.path("sbatch.log"));
  CHECK_THAT(calls, Catch::Contains("101 --parsable --export=ALL --array=0-1 --cpus-per-task=1"));
  CHECK_THAT(calls, Catch::Contains("102 --parsable --export=ALL --dependency=afterok:101"));
  CHECK_THAT(calls, Catch::Contains("--partition=test " + source_dir() + "/scripts/slurm/eval_array.sbatch"));
  CHECK_THAT(calls, Catch::Contains("--partition=test " + source_dir() + "/scripts/slurm/merge.sbatch"));
  for (int shard = 0; shard < 2; ++shard) {
    const std::string shard_dir = out + "/shard-" + std::to_string(shard) + "of2";
    const nlohmann::json manifest = nlohmann::json::parse(read_text(shard_dir + "/manifest.json"));
    CHECK(manifest.at("shard") == nlohmann::json({{"index", shard}, {"count", 2}}));
    CHECK(manifest.at("agent") == "frontier");  // EVAL_ARGS reached stegnav eval
    CHECK(std::filesystem::exists(out + "/slurm-logs/eval-101_" + std::to_string(shard) + ".log"));
  }
  CHECK(std::filesystem::exists(out + "/slurm-logs/merge-102.log"));
  check_equals_single_run(out + "/merged");

  // a task submitted again finds its folder and resumes it: nothing is run twice
  const std::string task_env = environment + " SLURM_ARRAY_TASK_ID=0 STEGNAV_ROOT=" + shell_quote(source_dir());
  const std::vector<std::string> before = lines_without_clock(out + "/shard-0of2/subtasks.jsonl");
  const CommandResult again =
      run_command(task_env + " bash " + shell_quote(source_dir() + "/scripts/slurm/eval_array.sbatch"));
  INFO(again.stderr_text);
  REQUIRE(again.exit_code == 0);
  CHECK_THAT(again.stderr_text, Catch::Contains("--resume"));
  CHECK(lines_without_clock(out + "/shard-0of2/subtasks.jsonl") == before);

  // a task outside the array is refused with one line
  const CommandResult outside =
      run_command(environment + " SLURM_ARRAY_TASK_ID=2 STEGNAV_ROOT=" + shell_quote(source_dir()) + " bash " +
                  shell_quote(source_dir() + "/scripts/slurm/eval_array.sbatch"));
  CHECK(outside.exit_code == 1);
  CHECK_THAT(outside.stderr_text, Catch::Contains("array task 2 is not below SHARDS=2"));
}

}  // namespace stegnav::test
