// stegnav gen-episodes: GOAT-Bench or ObjectNav episodes for generated scenes.
#include <cstdio>

#include <nlohmann/json.hpp>

#include "args.hpp"
#include "commands.hpp"
#include "stegnav/core/error.hpp"
#include "stegnav/dataset/split_generator.hpp"

namespace stegnav::cli {
namespace {

constexpr const char* kGenEpisodesHelp = R"(usage: stegnav gen-episodes --scenes DIR --out DIR --kind goat|objectnav
                            --episodes-per-scene N --seed S

Makes episodes for every scene folder in --scenes (HM3D layout, as
gen-scenes writes under <out>/scenes/<split>/: <NNNNN-name>/<name>.glb,
<name>.semantic.{glb,txt}, <name>.scene_info.json) and writes a split in
GOAT-Bench's layout: DIR/content/<name>.json.gz, image goals in
DIR/content/<name>/images/*.png, and DIR/generation.json (counts, timings).
`stegnav dataset stats DIR` summarises it. See docs/datasets.md.

options:
  --scenes DIR             folder of scene folders
  --out DIR                split folder to write (created when missing)
  --kind goat|objectnav    GOAT-Bench multi-modal episodes (5 to 10 subtasks) or
                           ObjectNav (HM3D) episodes over its six categories
  --episodes-per-scene N   >= 1
  --seed S                 a non-negative integer; the same seed gives the same split
)";

}  // namespace

int run_gen_episodes(const Arguments& arguments) {
  Args args("stegnav gen-episodes", arguments);
  if (args.flag("--help")) {
    std::printf("%s", kGenEpisodesHelp);
    return 0;
  }
  const std::string scenes_dir = args.required("--scenes");
  const std::string out_dir = args.required("--out");
  dataset::SplitGeneratorConfig config;
  config.kind = dataset::parse_episode_kind(args.required("--kind"));
  config.episodes_per_scene = args.integer("--episodes-per-scene", 0);
  config.seed = args.seed("--seed");
  args.finish();

  const dataset::SplitGenerationReport report = dataset::generate_split(
      scenes_dir, out_dir, config, [](const dataset::SceneGenerationRecord& r, size_t done, size_t total) {
        std::fprintf(stderr,
                     "gen-episodes: %zu/%zu %s: %zu episodes, %zu subtasks, %zu goals, %zu view points, %zu images "
                     "(%.1f s: load %.1f, view points %.1f, images %.1f)\n",
                     done, total, r.scene.c_str(), r.episodes, r.subtasks, r.goals, r.view_points, r.images,
                     r.seconds, r.load_seconds, r.view_point_seconds, r.image_seconds);
      });
  size_t episodes = 0, subtasks = 0;
  for (const dataset::SceneGenerationRecord& r : report.scenes) {
    episodes += r.episodes;
    subtasks += r.subtasks;
  }
  std::printf("wrote %zu %s episodes (%zu subtasks) for %zu scenes to %s/content in %.1f s\n", episodes,
              dataset::to_string(config.kind).c_str(), subtasks, report.scenes.size(), out_dir.c_str(),
              report.seconds);
  return 0;
}

}  // namespace stegnav::cli
