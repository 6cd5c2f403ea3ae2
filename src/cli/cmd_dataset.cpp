// stegnav dataset stats / compare: what an episode split (or one file) holds, and two splits side by side.
#include <cstdio>

#include <nlohmann/json.hpp>

#include "args.hpp"
#include "commands.hpp"
#include "stegnav/core/error.hpp"
#include "stegnav/dataset/dataset_stats.hpp"
#include "stegnav/dataset/split_compare.hpp"

namespace stegnav::cli {
namespace {

constexpr const char* kDatasetHelp = R"(usage: stegnav dataset stats PATH [--json]
       stegnav dataset compare REAL SYNTH [--json] [--scenes DIR [--scenes DIR]]

Summarises GOAT-Bench or ObjectNav episodes without their scenes: scenes,
episodes, subtasks, subtasks per modality (object, description, image),
subtasks per episode (min, median, max), target categories with counts,
description length and image-goal HFOV. PATH is a split folder (holding
content/<scene>.json.gz) or one episode file (.json.gz or .json).

compare: two GOAT-Bench splits side by side, measured the same way (a
Markdown table, one row a quantity): subtasks per episode, modality mix,
target categories, goal instances per scene, the share of description and
image subtasks with two or more same-category instances in the scene,
description length and what descriptions say (colour, room, left/right,
above/below, near, on), the start's Euclidean distance to the first goal,
storeys spanned, image-goal coverage, view points per instance. With
--scenes (the folder scene_id paths are relative to; the first for REAL, the
second for SYNTH, "-" for none) also annotated objects and rooms per scene,
navigable area and the start's geodesic to the first goal.

options:
  --json    one JSON object on stdout (stats: keys format, files, scenes,
            episodes, subtasks, per_modality, ...; compare: {"real": ...,
            "synth": ...})
  --scenes DIR   compare: the scenes of REAL, then of SYNTH
)";

}  // namespace

int run_dataset(const Arguments& arguments) {
  Args args("stegnav dataset", arguments);
  if (args.flag("--help")) {
    std::printf("%s", kDatasetHelp);
    return 0;
  }
  const bool json = args.flag("--json");
  const std::vector<std::string> scenes = args.values("--scenes");
  const std::vector<std::string> positionals = args.positionals();
  if (positionals.size() == 3 && positionals[0] == "compare") {
    if (scenes.size() > 2) throw Error("stegnav dataset compare: --scenes: at most two (REAL's, then SYNTH's)");
    args.finish();
    const auto scenes_of = [&](size_t k) { return k < scenes.size() && scenes[k] != "-" ? scenes[k] : std::string(); };
    const dataset::SplitProfile real = dataset::profile_split(positionals[1], scenes_of(0));
    const dataset::SplitProfile synth = dataset::profile_split(positionals[2], scenes_of(1));
    // what the reader ignores is reported, not fatal
    for (const dataset::SplitProfile* p : {&real, &synth}) {
      if (p->unmodelled_fields.empty()) continue;
      std::string fields;
      for (const auto& [field, count] : p->unmodelled_fields) fields += cat(fields.empty() ? "" : ", ", field, " (", count, ")");
      std::fprintf(stderr, "warning: dataset compare: %s: fields not modelled, ignored: %s\n", p->path.c_str(),
                   fields.c_str());
    }
    if (json) {
      std::printf("%s\n", nlohmann::json{{"real", dataset::to_json(real)}, {"synth", dataset::to_json(synth)}}.dump().c_str());
    } else {
      std::printf("%s", dataset::compare_markdown(real, synth).c_str());
    }
    return 0;
  }
  if (positionals.size() != 2 || positionals[0] != "stats") {
    throw Error("stegnav dataset: expected 'stats PATH' or 'compare REAL SYNTH' (see stegnav dataset --help)");
  }
  if (!scenes.empty()) throw Error("stegnav dataset stats: --scenes is an option of compare");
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
