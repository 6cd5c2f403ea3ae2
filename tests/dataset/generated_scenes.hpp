#pragma once
// Small generated houses for the dataset tests, written once per test run in
// HM3D's layout (<root>/scenes/val/<NNNNN-name>/) by the scene stage.
#include <memory>
#include <string>
#include <vector>

#include "stegnav/scene/hm3d_writer.hpp"
#include "stegnav/scene/house_generator.hpp"
#include "support/temp_dir.hpp"

namespace stegnav::test {

struct GeneratedScenes {
  TempDir root{"stegnav-dataset-scenes"};
  std::string scenes_dir;            // <root>/scenes/val
  std::vector<std::string> folders;  // one per house
};

// Houses of 3 to 5 rooms from seeds first_seed, first_seed + 1, ...; the
// same request in one run returns the same folders.
inline const GeneratedScenes& generated_scenes(std::uint64_t first_seed, int count) {
  static std::map<std::pair<std::uint64_t, int>, std::unique_ptr<GeneratedScenes>> cache;
  auto& slot = cache[{first_seed, count}];
  if (slot) return *slot;
  slot = std::make_unique<GeneratedScenes>();
  scene::GeneratorConfig config;
  config.plan.min_rooms = 3;
  config.plan.max_rooms = 5;
  config.plan.max_area_m2 = 90;
  const scene::FurnitureCatalog catalog = scene::make_generator_catalog(config);
  for (int k = 0; k < count; ++k) {
    const scene::GeneratedHouse house = scene::generate_house(first_seed + k, config, catalog);
    const scene::Hm3dScenePaths paths =
        scene::write_hm3d_scene(slot->root.root(), "val", house.name, house.house, house.info);
    slot->folders.push_back(paths.dir);
  }
  slot->scenes_dir = slot->root.root() + "/scenes/val";
  return *slot;
}

}  // namespace stegnav::test
