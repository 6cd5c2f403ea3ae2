// stegnav: a headless benchmark harness for embodied navigation.
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "commands.hpp"
#include "stegnav/core/error.hpp"
#include "stegnav/core/version.hpp"

namespace {

struct Command {
  const char* name;
  const char* summary;
  int (*run)(const stegnav::cli::Arguments&);
};

const Command kCommands[] = {
    {"render", "render RGB, depth and instance images of a scene from a camera pose", stegnav::cli::run_render},
    {"geodesic", "geodesic distance between two points on the scene's navmesh, as Habitat's", stegnav::cli::run_geodesic},
    {"navmesh", "bake a scene's Recast navmesh (or read its .navmesh), summarise it, write habitat-sim's file", stegnav::cli::run_navmesh},
    {"navgrid", "top-down picture of the navmesh: its islands, one storey or every one", stegnav::cli::run_navgrid},
    {"bench", "benchmarks (bench render: frames/s of the renderers)", stegnav::cli::run_bench},
    {"perception", "perception bench: the detector scored as an open-vocabulary detector (AP, persistence, cost)", stegnav::cli::run_perception},
    {"gen-scenes", "generate furnished houses in HM3D's file layout", stegnav::cli::run_gen_scenes},
    {"scene-sheet", "contact sheet of a generated scene: map and rendered views", stegnav::cli::run_scene_sheet},
    {"dataset", "dataset stats / compare: what an episode split holds; two splits side by side", stegnav::cli::run_dataset},
    {"gen-episodes", "generate GOAT-Bench or ObjectNav episodes for generated scenes", stegnav::cli::run_gen_episodes},
    {"tables", "the paper's tables and figures (CSV, Markdown, LaTeX, PNG) from run folders", stegnav::cli::run_tables},
    {"report", "a static HTML site of run folders: tables, every subtask, its decisions and prompts", stegnav::cli::run_report},
    {"merge", "merge the run folders of --shard i/N runs into one run", stegnav::cli::run_merge},
    {"eval", "evaluate an agent over a split into a crash-safe run folder", stegnav::cli::run_eval},
    {"sweep", "the five cumulative ablations (none .. full) side by side", stegnav::cli::run_sweep},
};

void print_usage() {
  std::printf("stegnav %s: headless benchmark harness for embodied navigation\n\n", stegnav::version_string().c_str());
  std::printf("usage: stegnav <command> [options]   (stegnav <command> --help for its options)\n\ncommands:\n");
  for (const Command& command : kCommands) std::printf("  %-14s %s\n", command.name, command.summary);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    print_usage();
    return argc < 2 ? 2 : 0;
  }
  if (std::string(argv[1]) == "--version") {
    std::printf("stegnav %s\n", stegnav::version_string().c_str());
    return 0;
  }
  const std::string name = argv[1];
  const std::vector<std::string> args(argv + 2, argv + argc);
  for (const Command& command : kCommands) {
    if (name != command.name) continue;
    try {
      return command.run(args);
    } catch (const stegnav::Error& e) {
      std::fprintf(stderr, "stegnav %s: error: %s\n", command.name, e.what());
      return 1;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "stegnav %s: internal error: %s\n", command.name, e.what());
      return 3;
    }
  }
  std::fprintf(stderr, "stegnav: unknown command '%s' (see stegnav --help)\n", name.c_str());
  return 2;
}
