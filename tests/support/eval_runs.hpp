#pragma once
// Helpers of the whole-run CLI tests (faults, kill and resume, secrets): the
// tiny split they evaluate, running stegnav from the source tree, and reading
// a run folder's files.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/run_command.hpp"

namespace stegnav::test {

// Runs `stegnav <arguments>` from the source tree (configs/ is found there);
// `environment` ("NAME=value ...", already quoted) is set for the binary only.
CommandResult stegnav_in_source(const std::string& arguments, const std::string& environment = "");

// Generates the split of tests/cli/eval_shard_cli_test.cpp under `root`: one
// generated house (seed 11, 3 to 4 rooms) in root/scenes/val and two GOAT
// episodes (seed 3; 7 + 5 = 12 subtasks) in root/episodes, or
// `episodes_per_scene` of them. REQUIREs success.
void make_tiny_split(const std::string& root, int episodes_per_scene = 2);
constexpr int kTinySplitSubtasks = 12;
constexpr int kTinySplitEpisodes = 2;

// configs/default.json with `changes` merged over it (JSON merge patch).
nlohmann::json default_config_with(const nlohmann::json& changes);
void write_json(const std::string& path, const nlohmann::json& value);

std::string read_text(const std::string& path);
// The non-empty lines of a .jsonl file, parsed.
std::vector<nlohmann::json> read_jsonl(const std::string& path);
// A results file's lines without their clock field, sorted.
std::vector<std::string> lines_without_clock(const std::string& path);
// summary.json without the clock fields (as eval::comparable_summary() does).
nlohmann::json comparable_summary(const std::string& run_dir);

// Every regular file under `dir`, recursively.
std::vector<std::string> files_under(const std::string& dir);

}  // namespace stegnav::test
