// stegnav dataset stats: what an episode split (or one file) holds.
#include <cstdio>

#include <nlohmann/json.hpp>

#include "args.hpp"
#include "commands.hpp"
#include "stegnav/core/error.hpp"
#include "stegnav/dataset/dataset_stats.hpp"

namespace stegnav::cli {
namespace {

constexpr const char* kDatasetHelp = R"(usage: stegnav dataset stats PATH [--json]

Summarises GOAT-Bench or ObjectNav episodes without their scenes: scenes,
episodes, subtasks, subtasks per modality (object, description, image),
subtasks per episode (min, median, max), target categories with counts,
description length and image-goal HFOV. PATH is a split folder (holding
content/<scene>.json.gz) or one episode file (.json.gz or .json).

options:
  --json    one JSON object on stdout (keys format, files, scenes, episodes,
            subtasks, per_modality, subtasks_per_episode, categories, ...)
)";

}  // namespace

int run_dataset(const Arguments& arguments) {
  Args args("stegnav dataset", arguments);
  if (args.flag("--help")) {
    std::printf("%s", kDatasetHelp);
    return 0;
  }
  const bool json = args.flag("--json");
  const std::vector<std::string> positionals = args.positionals();
  if (positionals.size() != 2 || positionals[0] != "stats") {
    throw Error("stegnav dataset: expected 'stats PATH' (see stegnav dataset --help)");
  }
  args.finish();
  const dataset::DatasetStats stats = dataset::read_dataset_stats(positionals[1]);
  if (json) {
    std::printf("%s\n", dataset::stats_to_json(stats).dump().c_str());
  } else {
    std::printf("%s", dataset::format_stats(stats).c_str());
  }
  return 0;
}

}  // namespace stegnav::cli
