#pragma once
// GOAT-Bench episodes for one generated scene (docs/datasets.md):
//  - an episode has min..max_subtasks subtasks drawn from a small pool of
//    target categories (min..max_targets), so targets repeat within an
//    episode as in GOAT-Bench (an object, described, then shown, ...) and
//    memory across subtasks pays;
//  - each subtask's modality is drawn with the shares of the real
//    val_unseen split (object 37%, description 32%, image 31%), nudged
//    towards them as the file fills and limited to what the category offers
//    (an instance with a unique description, one with image goals);
//  - a description or image subtask names the category's featured instance
//    of the episode (one a category), as GOAT-Bench repeats the same one;
//  - an episode keeps to one storey, as GOAT-Bench's do: its storey is drawn
//    by the storeys' goal counts, its categories have goals there, its
//    featured instances are there, and its start is on that storey's floor
//    (for an object subtask every instance of the category is a goal, as in
//    GOAT-Bench, other storeys' included);
//  - the start is a random point of the scene's island (uniform by area,
//    NavMeshQuery::random_point) with a random yaw, at
//    least min_start_distance_m (geodesic) from the first goal, and not in a
//    straight line to it where the house allows (min_geodesic_to_euclidean);
//    every goal is
//    on that island, so reachable;
//  - with verify_with_oracle, the geodesic oracle (oracle.hpp) must solve
//    the episode with the agent's discrete actions under the goat-official
//    protocol; otherwise another start, then other subtasks, are drawn (a
//    narrow passage can be on the navmesh yet not passable with 0.25 m steps
//    at the headings a start's yaw allows).
#include <cstdint>
#include <string>
#include <vector>

#include "stegnav/dataset/generation_scene.hpp"
#include "stegnav/dataset/goat_episode.hpp"
#include "stegnav/dataset/image_goals.hpp"
#include "stegnav/dataset/oracle.hpp"

namespace stegnav::dataset {

struct GoatGeneratorConfig {
  int episodes = 10;                    // episodes a scene, >= 1
  int min_subtasks = 5, max_subtasks = 10;  // GOAT-Bench's range
  double object_share = 0.37, description_share = 0.32, image_share = 0.31;  // val_unseen's mix
  int min_targets = 2, max_targets = 5;  // distinct categories an episode draws from
  double min_start_distance_m = 1.0;     // geodesic start -> first goal's nearest view point
  // geodesic / Euclidean distance from the start to the first goal's nearest
  // view point, at least this: a start in a straight line of sight of the
  // goal is drawn again (the min_geo_to_euc_ratio of OVON's and GOAT-Bench's
  // episode generators, 1.05), unless none of start_tries draws is (a house
  // of one room); 0 turns it off
  double min_geodesic_to_euclidean = 1.05;
  int start_tries = 200;                 // start nodes drawn for one draw of subtasks
  bool verify_with_oracle = true;        // keep only episodes the oracle solves
  OracleConfig oracle;                   // its body (GOAT-Bench's steps and turns) and stop distance
  int oracle_tries = 20;                 // starts tried with the oracle per draw of subtasks
  int plan_tries = 10;                   // draws of subtasks per episode before giving up
  std::string scene_dataset_config = "stegnav-generated";  // written as is
  ImageGoalConfig images;
  // Throws stegnav::Error naming the bad field.
  void validate() const;
};

struct GoatGenerationReport {
  size_t images = 0;           // image goals rendered
  double image_seconds = 0.0;  // time spent on them
  size_t describable = 0;      // goal instances with a unique description
  size_t rejected = 0;         // drawn episodes the oracle did not solve
  std::vector<SubtaskRecord> oracle_records;  // the oracle's runs of the kept episodes
};

// Draws every random choice from std::mt19937_64(seed). Throws
// stegnav::Error naming the scene when it offers no target or no start.
GoatFile generate_goat_file(const GenerationScene& scene, const GoatGeneratorConfig& config, std::uint64_t seed,
                            const ImageSink& images, GoatGenerationReport* report = nullptr);

}  // namespace stegnav::dataset
