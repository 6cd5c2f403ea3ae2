#pragma once
// Planning on the agent's own 2D map (never the simulator's): which cells
// the body can stand on, the shortest-path field from the agent, paths with
// string pulling, and the projection of a goal point onto the agent's island
// (see docs/mapping.md).
//
// A cell is traversable when it is free (or unexplored, with
// unexplored_traversable) and no occupied cell lies within agent_radius_m of
// its centre, an occupied cell counting as a solid square. The distance field
// is Dijkstra over 8-connected traversable cells with steps of r and r*sqrt(2)
// (a diagonal step needs both cells beside it traversable: no corner
// cutting); a step into an unexplored cell costs unexplored_cost_factor times
// as much. Built once per map; queries are const.
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "stegnav/core/json_fields.hpp"
#include "stegnav/mapping/occupancy_grid.hpp"

namespace stegnav::mapping {

struct GridPlannerConfig {
  double agent_radius_m = 0.18;  // body radius (in metres) kept from occupied cells, in [0, 2]
  // unexplored cells count as traversable (at a higher cost): optimistic
  // planning through unknown space. Off by default: paths and reachability
  // then only use space the agent has seen free.
  bool unexplored_traversable = false;
  double unexplored_cost_factor = 2.0;  // step cost multiplier into an unexplored cell, in [1, 100]
  // when the agent's own cell is not traversable (inflation touches it, or it
  // is still unexplored), the search starts from the nearest traversable cell
  // within this distance (in metres), in [0, 5]
  double start_search_radius_m = 0.5;
  // Throws stegnav::Error naming `where` and the field.
  void validate(const std::string& where) const;
  // The field list: read, written and compared through it (core/config_fields.hpp).
  template <typename Archive>
  void serialize(Archive* a) {
    a->field("agent_radius_m", &agent_radius_m);
    a->field("unexplored_traversable", &unexplored_traversable);
    a->field("unexplored_cost_factor", &unexplored_cost_factor);
    a->field("start_search_radius_m", &start_search_radius_m);
  }
};

// Reads the fields of `fields` over the defaults; unknown keys are errors.
GridPlannerConfig read_grid_planner_config(JsonFields fields);

class GridPlanner {
 public:
  // Copies the grid; runs the Dijkstra from agent_xz_m. Throws
  // stegnav::Error naming the bad field of `config`.
  GridPlanner(const OccupancyGrid2D& grid, const Vec2f& agent_xz_m, GridPlannerConfig config = {});

  const OccupancyGrid2D& grid() const { return grid_; }
  const GridPlannerConfig& config() const { return config_; }
  Vec2f agent_xz_m() const { return agent_xz_m_; }

  // The cell the search started from; nullopt when no traversable cell lies
  // within start_search_radius_m of the agent (then nothing is reachable).
  std::optional<CellIndex> start_cell() const { return start_; }

  // False outside the grid.
  bool traversable(CellIndex c) const { return grid_.contains(c) && traversable_[grid_.index(c)] != 0; }
  bool reachable(CellIndex c) const { return grid_.contains(c) && std::isfinite(field_m_[grid_.index(c)]); }
  // Dijkstra cost (in metres, octile steps, unexplored steps weighted) from
  // the start cell; infinity when unreachable or outside the grid.
  float field_cost_m(CellIndex c) const {
    return grid_.contains(c) ? field_m_[grid_.index(c)] : std::numeric_limits<float>::infinity();
  }
  // Length (in metres) of path_to(c), unexplored segments weighted as in the
  // field; nullopt when c is unreachable. Close to the Euclidean shortest
  // path of the body's centre; the octile field over-estimates it by up to 8%.
  std::optional<double> path_cost_m(CellIndex c) const;
  // World (x, z) waypoints from the agent (its position when its own cell is
  // the start cell, else the start cell's centre) to c's centre, string
  // pulled: consecutive waypoints see each other over traversable cells
  // (known-free ones only). Empty when c is unreachable.
  std::vector<Vec2f> path_to(CellIndex c) const;

  // The reachable cell nearest (Euclidean, to its centre) to a world point,
  // e.g. an object's centre; nullopt when none lies within max_distance_m.
  std::optional<CellIndex> nearest_reachable_cell(const Vec2f& point_xz_m,
                                                  double max_distance_m = std::numeric_limits<double>::infinity()) const;

  std::vector<std::uint8_t> island_mask() const;

  // True when every cell the segment a -> b crosses is traversable and, with
  // only_known_free, free (a segment through a cell corner checks both cells
  // beside it).
  bool line_of_sight(const Vec2f& a_xz_m, const Vec2f& b_xz_m, bool only_known_free = true) const;

 private:
  void inflate();
  void find_start();
  void run_dijkstra();
  // Shortens a string-pulled path by sliding its corners (path_to).
  void refine(std::vector<Vec2f>* path) const;

  OccupancyGrid2D grid_;
  GridPlannerConfig config_;
  Vec2f agent_xz_m_;
  std::vector<std::uint8_t> traversable_;
  std::vector<float> field_m_;
  std::vector<std::int32_t> parent_;  // cell index of the predecessor, -1 at the start
  std::optional<CellIndex> start_;
};

}  // namespace stegnav::mapping
