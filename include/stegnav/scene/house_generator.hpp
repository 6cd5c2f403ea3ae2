#pragma once
// Generating one house end to end: floor plan, furnishing, mesh, validation,
// retrying a failing layout with the next sub-seed.
//
// Attempt k (0-based) of house `seed` draws everything from
// std::mt19937_64(seed * 1000 + k): first the storey count
// (plan.storey_weights), then the floor plan (make_house_plan, storeys
// wall_height_m + the slab apart), then the furniture (furnish_house).
// When the only problems of an attempt are objects no view point sees, and
// they (with what rests on them) are at most max_unseen_share of the
// objects, they are taken out and the house is validated again, once: with
// hundreds of small objects a pillow behind a cushion is common, and HM3D's
// own annotations hold objects no goal is made of. The first attempt that passes validate_house() is kept, so the
// same seed, configuration and catalog always give the same house.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "stegnav/scene/catalog.hpp"
#include "stegnav/scene/floor_plan.hpp"
#include "stegnav/scene/house_layout.hpp"
#include "stegnav/scene/house_mesh.hpp"
#include "stegnav/scene/house_validation.hpp"
#include "stegnav/scene/scene_info.hpp"

namespace stegnav::scene {

struct GeneratorConfig {
  FloorPlanConfig plan;                  // storeys, room count and footprint ranges
  FurnishConfig furnish;                 // wall thickness, passages, door clearance
  float wall_height_m = 2.6f;            // walls and ceilings (in metres)
  int max_attempts = 20;                 // layouts tried per house before giving up, in [1, 1000]
  double max_unseen_share = 0.1;         // unseen objects taken out rather than the layout refused, in [0, 1]
  CatalogSource catalog = CatalogSource::primitives;  // which furniture catalogs (see make_generator_catalog)
  std::string assets_dir = "assets";     // where scripts/fetch-assets.sh put the Sweet Home 3D files
  std::string category_rules = "configs/catalog_categories.json";  // SH3D name -> category rules (under the data root when relative)
  HouseValidationConfig validation;      // agent size, view and overlap checks
  // Throws stegnav::Error naming the bad field.
  void validate() const;
  // The mesh settings of a house (material_seed set per house).
  HouseMeshConfig mesh_config(std::uint64_t material_seed) const;
};

struct GeneratedHouse {
  std::string name;        // scene name, "NNNNN-xxxxxxxx" (scene_name(seed))
  std::uint64_t seed = 0;  // the house seed
  std::uint64_t sub_seed = 0;  // seed * 1000 + k of the accepted attempt
  HouseLayout layout;
  HouseMeshConfig mesh_config;
  HouseMesh house;
  SceneInfo info;
  HouseValidation validation;  // of the accepted attempt
  int attempts = 0;            // layouts tried, the accepted one included
  int unseen_removed = 0;      // objects taken out of the accepted layout because no view point saw them
  // failing attempts by reason: a HouseCheck name ("object_not_seen", ...) or
  // "floor_plan" (no plan could be made); an attempt counts once per reason
  std::map<std::string, int> failures_by_reason;
  std::vector<std::string> failure_details;  // the first problem of each failing attempt
};

// Throws stegnav::Error (with the failures by reason) when no attempt passes,
// or for a bad config. `catalog` must be the one the layouts are furnished
// from; it is only read (its models are loaded on first use).
GeneratedHouse generate_house(std::uint64_t seed, const GeneratorConfig& config, const FurnitureCatalog& catalog);

// "NNNNN-xxxxxxxx" as HM3D names scenes ("00800-TEEsavR23oF"): seed mod 100000
// in five digits, then 8 letters (a-z, A-Z) drawn from a hash of the seed.
std::string scene_name(std::uint64_t seed);

// The catalog a config asks for, with every mapped model loaded
// (preload_models): items whose model fails are dropped with a warning and
// listed in *report. For sh3d and both, throws stegnav::Error telling to run
// scripts/fetch-assets.sh when config.assets_dir holds no Sweet Home 3D
// catalog.
FurnitureCatalog make_generator_catalog(const GeneratorConfig& config, ModelLoadReport* report = nullptr);

}  // namespace stegnav::scene
