#pragma once
// Helpers of the CLI tests (and of the eval tests that read files back):
// running stegnav, the tiny split the whole-run tests evaluate, and reading
// a run folder's files.
#include <string>
#include <tuple>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/run_command.hpp"

namespace stegnav::test {

// Runs `stegnav <arguments>` in the current directory.
CommandResult run_stegnav(const std::string& arguments);

// The shell command that runs `stegnav <arguments>` from the source tree
// (configs/ is found there), with `environment` ("NAME=value ...", already
// quoted) set for the binary only; for callers that wrap it (ulimit, bash -c).
std::string stegnav_in_source_command(const std::string& arguments, const std::string& environment = "");
// Runs stegnav_in_source_command(arguments, environment).
CommandResult stegnav_in_source(const std::string& arguments, const std::string& environment = "");

// Generates the split of tests/cli/eval_shard_cli_test.cpp under `root`: one
// generated house (seed 11, 3 to 4 rooms) in root/scenes/val and two GOAT
// episodes (seed 3) in root/episodes, or `episodes_per_scene` of them.
// REQUIREs success. The generator is seeded, but how many subtasks it writes
// depends on the compiler's floating point (7 + 5 = 12 with gcc -O3, 17 with
// clang -O1): tests count them with tiny_split_subtasks().
void make_tiny_split(const std::string& root, int episodes_per_scene = 2);
constexpr int kTinySplitEpisodes = 2;
// The subtasks of the split under `root` (every episode file of root/episodes).
int tiny_split_subtasks(const std::string& root);

// configs/default.json with `changes` merged over it (JSON merge patch).
nlohmann::json default_config_with(const nlohmann::json& changes);
void write_json(const std::string& path, const nlohmann::json& value);

// The whole file, byte for byte ("" when it cannot be read).
std::string read_text(const std::string& path);
// writes `text` to `path` (its folders made first)
void write_text(const std::string& path, const std::string& text);
// The non-empty lines of `text`, without their '\n'.
std::vector<std::string> non_empty_lines(const std::string& text);
// The non-empty lines of a .jsonl file, parsed.
std::vector<nlohmann::json> read_jsonl(const std::string& path);
// A results file's lines without their clock field, sorted (the order lines
// are written in depends on the threads; their content must not).
std::vector<std::string> lines_without_clock(const std::string& path);
// What identifies a subtask result line in a run: (scene, episode, index).
using SubtaskKey = std::tuple<std::string, std::string, int>;
SubtaskKey subtask_key(const nlohmann::json& line);
// A run summary without its clock fields, wall_seconds and timing (as
// results::comparable_summary() does).
nlohmann::json summary_without_clock(nlohmann::json summary);
// run_dir/summary.json, read, without its clock fields.
nlohmann::json comparable_summary(const std::string& run_dir);

// Every regular file under `dir`, recursively.
std::vector<std::string> files_under(const std::string& dir);

}  // namespace stegnav::test
