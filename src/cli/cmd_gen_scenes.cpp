// stegnav gen-scenes: procedural furnished houses written in HM3D's layout.
#include <chrono>
#include <filesystem>
#include <cmath>
#include <ctime>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>

#include "args.hpp"
#include "commands.hpp"
#include "stegnav/core/json_fields.hpp"
#include "stegnav/core/version.hpp"
#include "stegnav/scene/hm3d_writer.hpp"
#include "stegnav/scene/house_generator.hpp"

namespace stegnav::cli {
namespace {

constexpr const char* kGenScenesHelp = R"(usage: stegnav gen-scenes --out DIR --count N --seed S [options]

Generates N furnished houses (scene k from seed S + k) and writes each in
HM3D's layout under DIR/scenes/<split>/<NNNNN-name>/: <name>.glb (render
mesh), <name>.semantic.glb, <name>.semantic.txt and <name>.scene_info.json
(rooms, doors, objects and their relations). Every house is checked with the
simulator before it is written (each object seen from a navigable point, no
intersections, all rooms connected); a failing layout is retried with the
next sub-seed. The same seed always gives byte-identical files. Progress goes
to stderr; a summary to stdout and to DIR/scenes/<split>/generation.json.

options:
  --out DIR            output root (created when missing)
  --count N            number of houses, >= 1
  --seed S             seed of the first house (a non-negative integer)
  --catalog NAME       primitives (default, built in), sh3d or both (Sweet Home 3D
                       models: run scripts/fetch-assets.sh first)
  --assets DIR         where fetch-assets.sh put the models (default: assets, in the current folder)
  --category-rules F   SH3D name -> category rules (default: configs/catalog_categories.json,
                       in the current folder)
  --min-rooms A        fewest rooms a house, stair rooms not counted (default 8)
  --max-rooms B        most rooms a house (default 20)
  --storeys N          1, 2 or 3 storeys every house (default: drawn, 28 % one,
                       50 % two, 22 % three, as HM3D's multi-level share)
  --split NAME         folder under scenes/ (default: val)
  --max-attempts K     layouts tried per house before giving up (default 20)
)";

std::string format_seconds(double s) {
  if (s < 90) return cat(static_cast<int>(s + 0.5), " s");
  if (s < 5400) return cat(static_cast<int>(s / 60 + 0.5), " min");
  return cat(static_cast<int>(s / 3600 + 0.5), " h");
}

struct Totals {
  size_t scenes = 0, rooms = 0, objects = 0, triangles = 0, dropped_items = 0, primitive_fallbacks = 0, retyped_rooms = 0, unseen_removed = 0;
  int attempts = 0;
  std::map<std::string, int> failures;
  std::map<std::string, int> storeys;  // houses by storey count ("1", "2", "3")
  nlohmann::json skipped = nlohmann::json::array();  // houses with no valid layout
};

nlohmann::json scene_record(const scene::GeneratedHouse& h, const scene::Hm3dScenePaths& paths, double seconds,
                            double cpu_seconds) {
  return {{"scene", h.name},
          {"seed", h.seed},
          {"sub_seed", h.sub_seed},
          {"glb", paths.glb},
          {"rooms", h.layout.plan.rooms.size()},
          {"storeys", h.layout.plan.storeys},
          {"objects", h.layout.objects.size()},
          {"dropped_items", h.layout.dropped_items},
          {"primitive_fallbacks", scene::count_primitive_fallbacks(h.layout)},
          {"retyped_rooms", h.layout.retyped_rooms},
          {"unseen_removed", h.unseen_removed},
          {"triangles", h.house.mesh.triangle_count()},
          {"attempts", h.attempts},
          {"failures_by_reason", h.failures_by_reason},
          {"failure_details", h.failure_details},
          {"seconds", std::round(seconds * 1000.0) / 1000.0},
          {"cpu_seconds", std::round(cpu_seconds * 1000.0) / 1000.0}};
}

}  // namespace

int run_gen_scenes(const Arguments& arguments) {
  Args args("stegnav gen-scenes", arguments);
  if (args.flag("--help")) {
    std::printf("%s", kGenScenesHelp);
    return 0;
  }
  const std::string out_dir = args.required("--out");
  const int count = args.integer("--count", 0);
  const std::uint64_t first_seed = args.seed("--seed");
  scene::GeneratorConfig config;
  config.catalog = scene::parse_catalog_source(args.value("--catalog").value_or("primitives"));
  config.assets_dir = args.value("--assets").value_or(config.assets_dir);
  config.category_rules = args.value("--category-rules").value_or(config.category_rules);
  config.plan.min_rooms = args.integer("--min-rooms", config.plan.min_rooms);
  config.plan.max_rooms = args.integer("--max-rooms", config.plan.max_rooms);
  const int storeys = args.integer("--storeys", 0);  // 0: drawn
  if (storeys != 0) {
    if (storeys < 1 || storeys > 3) throw Error(cat("stegnav gen-scenes: --storeys = ", storeys, ": must be 1, 2 or 3"));
    config.plan.storey_weights.assign(static_cast<size_t>(storeys), 0.0f);
    config.plan.storey_weights.back() = 1.0f;
  }
  config.max_attempts = args.integer("--max-attempts", config.max_attempts);
  const std::string split = args.value("--split").value_or("val");
  args.finish();
  if (count < 1) throw Error(cat("stegnav gen-scenes: --count = ", count, ": must be >= 1"));
  config.validate();
  scene::hm3d_scene_paths(out_dir, split, scene::scene_name(first_seed));  // checks the split early

  const auto start = std::chrono::steady_clock::now();
  scene::ModelLoadReport models;
  const scene::FurnitureCatalog catalog = scene::make_generator_catalog(config, &models);
  std::fprintf(stderr, "gen-scenes: catalog %s: %zu items, %zu models loaded, %zu failed (%.1f s)\n",
               std::string(scene::to_string(config.catalog)).c_str(), catalog.items().size(), models.loaded,
               models.failed.size(), models.seconds);

  Totals totals;
  nlohmann::json records = nlohmann::json::array();
  const auto generation_start = std::chrono::steady_clock::now();
  for (int k = 0; k < count; ++k) {
    const auto scene_start = std::chrono::steady_clock::now();
    const std::clock_t cpu_start = std::clock();
    scene::GeneratedHouse house;
    try {
      house = scene::generate_house(first_seed + k, config, catalog);
    } catch (const Error& e) {
      // a house no layout of which validates is skipped, counted, and the run goes on
      std::fprintf(stderr, "warning: gen-scenes: %d/%d skipped: %s\n", k + 1, count, e.what());
      totals.skipped.push_back({{"seed", first_seed + k}, {"scene", scene::scene_name(first_seed + k)}, {"error", e.what()}});
      continue;
    }
    const scene::Hm3dScenePaths paths = scene::write_hm3d_scene(out_dir, split, house.name, house.house, house.info);
    const auto now = std::chrono::steady_clock::now();
    const double scene_s = std::chrono::duration<double>(now - scene_start).count();
    const double elapsed_s = std::chrono::duration<double>(now - generation_start).count();

    totals.scenes += 1;
    totals.rooms += house.layout.plan.rooms.size();
    totals.objects += house.layout.objects.size();
    totals.triangles += house.house.mesh.triangle_count();
    totals.dropped_items += house.layout.dropped_items;
    totals.primitive_fallbacks += static_cast<size_t>(scene::count_primitive_fallbacks(house.layout));
    totals.retyped_rooms += static_cast<size_t>(house.layout.retyped_rooms);
    totals.unseen_removed += static_cast<size_t>(house.unseen_removed);
    totals.attempts += house.attempts;
    ++totals.storeys[std::to_string(house.layout.plan.storeys)];
    for (const auto& [reason, n] : house.failures_by_reason) totals.failures[reason] += n;
    const double cpu_s = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
    records.push_back(scene_record(house, paths, scene_s, cpu_s));

    const double rate = (k + 1) / elapsed_s;
    std::fprintf(stderr, "gen-scenes: %d/%d %s (%zu rooms, %zu objects, %d attempt%s, %.2f s), %.2f scenes/s, ETA %s\n",
                 k + 1, count, house.name.c_str(), house.layout.plan.rooms.size(),
                 house.layout.objects.size(), house.attempts, house.attempts == 1 ? "" : "s", scene_s, rate,
                 format_seconds((count - k - 1) / rate).c_str());
  }
  const double total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const nlohmann::json summary = {
      {"stegnav_version", version_string()},
      {"catalog", std::string(scene::to_string(config.catalog))},
      {"first_seed", first_seed},
      {"split", split},
      {"scenes", totals.scenes},
      {"skipped", totals.skipped},
      {"storeys", totals.storeys},
      {"rooms", totals.rooms},
      {"objects", totals.objects},
      {"triangles", totals.triangles},
      {"attempts", totals.attempts},
      {"failures_by_reason", totals.failures},
      {"dropped_items", totals.dropped_items},
      {"primitive_fallbacks", totals.primitive_fallbacks},
      {"retyped_rooms", totals.retyped_rooms},
      {"unseen_removed", totals.unseen_removed},
      {"models_failed", models.failed},
      {"seconds", std::round(total_s * 1000.0) / 1000.0},
      {"per_scene", records},
  };
  const std::string summary_path = cat(out_dir, "/scenes/", split, "/generation.json");
  std::filesystem::create_directories(std::filesystem::path(summary_path).parent_path());
  write_json_file(summary_path, summary);
  if (totals.scenes == 0) {
    throw Error(cat("stegnav gen-scenes: every one of the ", count, " houses was skipped (no valid layout in ",
                    config.max_attempts, " attempts; see ", summary_path, ")"));
  }
  std::printf("generated %zu scenes in %s/scenes/%s: %zu rooms, %zu objects, %zu triangles, %d attempts "
              "(%d retried), %zu skipped, %zu models failed to load, %.1f s\n",
              totals.scenes, out_dir.c_str(), split.c_str(), totals.rooms, totals.objects, totals.triangles,
              totals.attempts, totals.attempts - static_cast<int>(totals.scenes), totals.skipped.size(),
              models.failed.size(), total_s);
  return 0;
}

}  // namespace stegnav::cli
