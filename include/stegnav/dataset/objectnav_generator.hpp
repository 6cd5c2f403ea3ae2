#pragma once
// ObjectNav (HM3D) episodes for one generated scene: one target category an
// episode, of the six ObjectNav categories the scene has goals of; the
// category is the one used least so far across the split (counts kept by
// the caller), so a split is balanced over the six. The start is a random
// node of the scene's island with a random yaw, its geodesic distance to
// the nearest view point of the category within [min, max]_geodesic_m,
// recorded in info.geodesic_distance. With verify_with_oracle the geodesic
// oracle (oracle.hpp) must reach it under the goat-official protocol (0.25 m).
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "stegnav/dataset/generation_scene.hpp"
#include "stegnav/dataset/objectnav_episode.hpp"
#include "stegnav/dataset/oracle.hpp"

namespace stegnav::dataset {

struct ObjectNavGeneratorConfig {
  int episodes = 10;             // episodes a scene, >= 1
  double min_geodesic_m = 1.0;   // start -> nearest view point (in metres)
  double max_geodesic_m = 30.0;
  int start_tries = 200;         // start nodes drawn per episode before giving up
  bool verify_with_oracle = true;  // keep only starts the oracle solves
  OracleConfig oracle;
  std::string scene_dataset_config = "stegnav-generated";
};

struct ObjectNavGenerationReport {
  size_t rejected = 0;                        // starts the oracle did not solve
  std::vector<SubtaskRecord> oracle_records;  // the oracle's runs of the kept episodes
};

// `category_counts` holds the episodes made so far per category (across the
// split) and is updated. Throws stegnav::Error naming the scene when it has
// none of the six categories, or no start qualifies.
ObjectNavFile generate_objectnav_file(const GenerationScene& scene, const ObjectNavGeneratorConfig& config,
                                      std::uint64_t seed, std::map<std::string, size_t>* category_counts,
                                      ObjectNavGenerationReport* report = nullptr);

}  // namespace stegnav::dataset
