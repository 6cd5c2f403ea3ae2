#pragma once
// The agent's 3D occupancy map: an OctoMap octree filled from its own depth
// frames, and its 2D projection over the body's height band (see
// docs/mapping.md for the method and the measured cost). OctoMap stays
// behind a pimpl: no octomap header here.
//
// Heights are relative to the floor under the agent (floor_y_m, the feet's y
// from odometry). With r = resolution_m, a voxel column becomes
//   occupied   if any occupied voxel lies in the obstacle band: from the voxel
//              holding floor_y + min_obstacle_height_m up to the voxel holding
//              floor_y + agent_height_m;
//   free       else if any known voxel lies in the band or in the floor layer
//              (the voxels from floor_y - r up to the obstacle band: a depth
//              point on the floor is free-space evidence for its column), or
//              the body itself stood on the column (mark_footprint);
//   unexplored otherwise.
// Only the part of each ray inside the band and floor layer is inserted into
// the octree: the 2D map needs nothing above the body, and a level camera
// looks above it with half its pixels. A drop in the floor (stairs down) is
// not detected: its column reads free.
//
// Speed: beside the octree a private column cache keeps each column's 2D
// state and a copy of every inserted voxel's log-odds, so grid() reads no
// octree node and a frame's rays are deduplicated without hash sets; octree
// updates are lazy (inner nodes and pruning are brought up to date every 32
// frames and before leaf_count()). The result is the same as eager OctoMap
// updates with a tree search per column (tests/mapping/occupancy_map_test.cpp
// compares the two on rendered views).
#include <cstddef>
#include <memory>

#include "stegnav/core/json_fields.hpp"
#include "stegnav/core/observation.hpp"
#include "stegnav/mapping/occupancy_grid.hpp"

namespace stegnav::mapping {

struct OccupancyMapConfig {
  double resolution_m = 0.1;   // voxel side and 2D cell side (in metres), in [0.02, 1]
  double max_range_m = 5.0;    // a depth point farther than this (range, in metres) only clears
                               // free space up to max_range_m and marks nothing occupied; in (0, 100]
  int pixel_stride = 4;        // every pixel_stride-th pixel in x and y is used, in [1, 64]
  double min_obstacle_height_m = 0.15;  // above the floor (in metres): lower points are floor, in (0, 1]
  double agent_height_m = 1.41;         // top of the obstacle band above the floor (in metres),
                                        // the body's height (GOAT-Bench's 1.41 m), in (min_obstacle, 5]
  int grid_margin_cells = 10;  // unexplored border added around the known extent in grid(), in [0, 1000]
  double hit_probability = 0.7;   // OctoMap sensor model: occupancy after a hit, in (0.5, 1)
  double miss_probability = 0.4;  // OctoMap sensor model: occupancy after a miss, in (0, 0.5)
  // Throws stegnav::Error naming `where` and the field.
  void validate(const std::string& where) const;
  // The field list: read, written and compared through it (core/config_fields.hpp).
  template <typename Archive>
  void serialize(Archive* a) {
    a->field("resolution_m", &resolution_m);
    a->field("max_range_m", &max_range_m);
    a->field("pixel_stride", &pixel_stride);
    a->field("min_obstacle_height_m", &min_obstacle_height_m);
    a->field("agent_height_m", &agent_height_m);
    a->field("grid_margin_cells", &grid_margin_cells);
    a->field("hit_probability", &hit_probability);
    a->field("miss_probability", &miss_probability);
  }
};

// Reads the fields of `fields` over the defaults; unknown keys are errors.
OccupancyMapConfig read_occupancy_map_config(JsonFields fields);

// What one integrate() call did (for measurements and tests).
struct IntegrateStats {
  size_t pixels_used = 0;     // sampled pixels with a depth reading
  size_t rays_cast = 0;       // rays left after the per-voxel endpoint deduplication
  size_t free_updates = 0;    // voxels updated as free
  size_t occupied_updates = 0;  // voxels updated as occupied
  size_t unchanged_updates = 0;  // of those, voxels already clamped at the bound the update pushes
                                 // towards (OctoMap leaves them as they are; no octree access)
};

// Not thread-safe (grid() updates a cache); one map per episode.
class OccupancyMap {
 public:
  // Throws stegnav::Error naming the bad field.
  explicit OccupancyMap(OccupancyMapConfig config = {});
  ~OccupancyMap();
  OccupancyMap(OccupancyMap&&) noexcept;
  OccupancyMap& operator=(OccupancyMap&&) noexcept;

  // Inserts one depth frame seen from view.camera (depth 0 or not finite =
  // no reading: nothing is cleared along it).
  IntegrateStats integrate(const View& view, float floor_y_m);
  // The body stands here: the columns within radius_m of (x, z) are free
  // (they are not occupied by anything the body collides with).
  void mark_footprint(const Vec3f& position_m, float radius_m);
  // The 2D projection for the band above floor_y_m, over the known extent
  // plus grid_margin_cells; an empty grid before anything is known. Only the
  // columns touched since the last call are recomputed (all of them when
  // floor_y_m moves to another voxel layer).
  OccupancyGrid2D grid(float floor_y_m) const;

  const OccupancyMapConfig& config() const { return config_; }
  // Leaves in the octree after pruning (memory grows with it); prunes first.
  size_t leaf_count() const;

 private:
  struct Impl;
  OccupancyMapConfig config_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace stegnav::mapping
