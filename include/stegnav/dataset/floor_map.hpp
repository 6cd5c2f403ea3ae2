#pragma once
// The ground truth a bird's-eye map of a scene is drawn over: where the floor
// is navigable (the navmesh sampled at 5 cm: every surface over a cell with
// its height, so a map can show one storey) and every annotated instance's
// box. Evaluation-side pictures (stegnav tables, stegnav report) read it;
// never an agent.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "stegnav/core/geometry.hpp"

namespace stegnav::dataset {

struct FloorMap {
  struct Cell {
    int x = 0, z = 0;      // column indices; (0, 0) has its corner at the origin
    float floor_m = 0.0f;  // the floor's height there (a column may hold several floors)
  };
  double origin_x_m = 0.0, origin_z_m = 0.0;  // corner (min x, min z) of column (0, 0)
  double cell_m = 0.05;                       // column side (in metres)
  std::vector<Cell> cells;                    // every navigable cell
  std::map<std::uint32_t, Box3f> object_boxes;  // every instance's box, by semantic id
};

// Loads the mesh and its semantics and the navmesh the run walked on: the
// .navmesh beside the mesh when baked with the "navmesh" section of the
// run's config (as manifest.json records it; absent or unreadable:
// GOAT-Bench's, sim::goat_navmesh_settings), else baked with it. Throws
// stegnav::Error naming the file when it cannot be read.
FloorMap load_floor_map(const std::string& mesh_path, const nlohmann::json& navmesh_section);

// A key naming the map load_floor_map would build (mesh and navmesh settings), for caches.
std::string floor_map_key(const std::string& mesh_path, const nlohmann::json& navmesh_section);

}  // namespace stegnav::dataset
