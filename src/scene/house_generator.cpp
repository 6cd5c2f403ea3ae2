// One house end to end, retrying failing layouts with the next sub-seed.
#include "stegnav/scene/house_generator.hpp"

#include <cstdio>
#include <filesystem>
#include <algorithm>
#include <optional>
#include <set>

#include "stegnav/core/data_paths.hpp"
#include "stegnav/core/error.hpp"
#include "stegnav/core/log.hpp"
#include "stegnav/scene/furnish_house.hpp"

namespace stegnav::scene {
namespace {

std::uint64_t splitmix64(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

std::string summary(const std::map<std::string, int>& failures) {
  std::string text;
  for (const auto& [reason, count] : failures) text += cat(text.empty() ? "" : ", ", reason, " x", count);
  return text;
}

// The layout without the objects no view point sees and what rests on them,
// when those are all its problems and at most max_share of its objects;
// else nullopt.
std::optional<HouseLayout> without_unseen(const HouseLayout& layout, const HouseValidation& validation,
                                          double max_share, int* removed) {
  if (validation.ok()) return std::nullopt;
  std::vector<bool> drop(layout.objects.size(), false);
  for (const HouseProblem& problem : validation.problems) {
    if (problem.check != HouseCheck::object_not_seen || problem.object < 0) return std::nullopt;
    drop[static_cast<size_t>(problem.object)] = true;
  }
  // supports come before what they hold, so one pass in order finds every dependant
  for (size_t i = 0; i < layout.objects.size(); ++i) {
    const int support = layout.objects[i].support;
    STEGNAV_CHECK(support < static_cast<int>(i), "a support comes before what it holds");
    if (support >= 0 && drop[static_cast<size_t>(support)]) drop[i] = true;
  }
  const auto count = static_cast<int>(std::count(drop.begin(), drop.end(), true));
  if (count > max_share * static_cast<double>(layout.objects.size())) return std::nullopt;
  HouseLayout out = layout;
  out.objects.clear();
  std::vector<int> index(layout.objects.size(), -1);
  for (size_t i = 0; i < layout.objects.size(); ++i) {
    if (drop[i]) continue;
    index[i] = static_cast<int>(out.objects.size());
    PlacedObject object = layout.objects[i];
    if (object.support >= 0) object.support = index[static_cast<size_t>(object.support)];
    out.objects.push_back(object);
  }
  *removed = count;
  return out;
}

}  // namespace

void GeneratorConfig::validate() const {
  plan.validate();
  if (!(furnish.wall_thickness_m > 0.0f && furnish.wall_thickness_m <= 0.5f)) {
    throw Error(cat("generator: furnish.wall_thickness_m = ", furnish.wall_thickness_m, ": must be in (0, 0.5]"));
  }
  if (!(max_unseen_share >= 0.0 && max_unseen_share <= 1.0)) {
    throw Error(cat("generator: max_unseen_share = ", max_unseen_share, ": must be in [0, 1]"));
  }
  if (max_attempts < 1 || max_attempts > 1000) {
    throw Error(cat("generator: max_attempts = ", max_attempts, ": must be in [1, 1000]"));
  }
  mesh_config(0).validate();
  validation.validate();
}

HouseMeshConfig GeneratorConfig::mesh_config(std::uint64_t material_seed) const {
  HouseMeshConfig mesh;
  mesh.wall_height_m = wall_height_m;
  mesh.wall_thickness_m = furnish.wall_thickness_m;
  mesh.material_seed = material_seed;
  return mesh;
}

std::string scene_name(std::uint64_t seed) {
  static const char kLetters[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ";
  char number[8];
  std::snprintf(number, sizeof(number), "%05u", static_cast<unsigned>(seed % 100000));
  std::string name = cat(number, "-");
  std::uint64_t hash = splitmix64(seed);
  for (int k = 0; k < 8; ++k) {
    if (k == 4) hash = splitmix64(hash);  // 4 letters use 23 bits, fresh bits for the rest
    name += kLetters[hash % 52];
    hash /= 52;
  }
  return name;
}

GeneratedHouse generate_house(std::uint64_t seed, const GeneratorConfig& config, const FurnitureCatalog& catalog) {
  config.validate();
  GeneratedHouse out;
  out.seed = seed;
  out.name = scene_name(seed);
  for (int k = 0; k < config.max_attempts; ++k) {
    const std::uint64_t sub_seed = seed * 1000 + static_cast<std::uint64_t>(k);
    ++out.attempts;
    std::mt19937_64 rng(sub_seed);
    const HouseMeshConfig mesh_config = config.mesh_config(sub_seed);
    FloorPlan plan;
    try {
      const int storeys = draw_storeys(config.plan, &rng);
      plan = make_house_plan(config.plan, storeys, mesh_config.wall_height_m + mesh_config.floor_thickness_m, &rng);
    } catch (const Error& e) {
      ++out.failures_by_reason["floor_plan"];
      out.failure_details.push_back(cat("attempt ", k, ": ", e.what()));
      continue;
    }
    HouseLayout layout = furnish_house(plan, catalog, config.furnish, &rng);
    HouseMesh house = build_house_mesh(layout, catalog, mesh_config);
    HouseValidation validation = validate_house(out.name, layout, house, mesh_config, config.validation);
    int removed = 0;
    if (std::optional<HouseLayout> seen = without_unseen(layout, validation, config.max_unseen_share, &removed)) {
      // once: the objects no view point sees are taken out, and the house checked again
      layout = std::move(*seen);
      house = build_house_mesh(layout, catalog, mesh_config);
      validation = validate_house(out.name, layout, house, mesh_config, config.validation);
    }
    if (!validation.ok()) {
      std::set<std::string> reasons;
      for (const HouseProblem& problem : validation.problems) reasons.insert(to_string(problem.check));
      for (const std::string& reason : reasons) ++out.failures_by_reason[reason];
      out.failure_details.push_back(cat("attempt ", k, ": ", validation.problems.front().detail));
      log_debug(out.name, ": attempt ", k, " rejected: ", validation.problems.front().detail);
      continue;
    }
    out.sub_seed = sub_seed;
    out.unseen_removed = removed;
    out.mesh_config = mesh_config;
    out.info = make_scene_info(out.name, layout, house, catalog, mesh_config);
    out.layout = std::move(layout);
    out.house = std::move(house);
    out.validation = std::move(validation);
    return out;
  }
  throw Error(cat("house ", seed, " (", out.name, "): no valid layout in ", config.max_attempts,
                  " attempts (", summary(out.failures_by_reason), "); last: ", out.failure_details.back()));
}

FurnitureCatalog make_generator_catalog(const GeneratorConfig& config, ModelLoadReport* report) {
  CategoryRules rules;
  if (config.catalog != CatalogSource::primitives) {
    const std::filesystem::path sh3d = std::filesystem::path(config.assets_dir) / "sh3d";
    std::error_code ec;
    if (!std::filesystem::is_directory(sh3d, ec)) {
      throw Error(cat(config.assets_dir, ": the Sweet Home 3D assets are missing (no ", sh3d.string(),
                      "); run scripts/fetch-assets.sh ", config.assets_dir, " to fetch them, or use --catalog primitives"));
    }
    rules = CategoryRules::read_file(resolve_data_path(config.category_rules));
  }
  return preload_models(make_catalog(config.catalog, config.assets_dir, rules), report);
}

}  // namespace stegnav::scene
