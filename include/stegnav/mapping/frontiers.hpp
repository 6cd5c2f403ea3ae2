#pragma once
// Frontier regions of the agent's map, as in the paper's appendix
// (occupancy-aware frontier grounding; docs/mapping.md):
//  1. frontier cells: free cells with at least one 4-neighbour unexplored
//     (outside the grid counts as unexplored) in the agent-connected free
//     space, i.e. the free cells 8-connected through free cells to the
//     planner's reachable island. Free cells next to a wall are not
//     traversable (inflation) but still count, so a frontier along a wall or
//     behind a gap narrower than the body is found; its `reachable` says
//     whether the body can get near it.
//  2. regions: 8-connected clusters of frontier cells;
//  3. a region whose cells span more than max_span_deg around the agent
//     (angular extent seen from the agent's position) is cut into
//     ceil(span / max_span_deg) equal angular sectors, each re-clustered;
//  4. a region is dropped when the unexplored area it opens onto is under
//     min_cells cells: the unexplored cells (outside the grid included)
//     within gain_dilation_m of it that its cells reach through unexplored
//     cells. That is the size 3D-Mem, whose settings the paper's appendix
//     uses, compares with its minimum (the unexplored cells of the frontier
//     area), rather than the length of the edge: a 0.9 m doorway onto an
//     unseen room (a 9-cell edge) is kept, a speck left unseen between two
//     rays or a shallow niche is not;
//  5. per region: centre (the region cell nearest to its centroid, so it
//     lies on the frontier), gain (unexplored area within gain_dilation_m of
//     any region cell, outside the grid included), approach cell (the
//     reachable cell nearest to the centre within approach_radius_m),
//     reachability and path cost from the agent (GridPlanner::path_cost_m).
#include <optional>
#include <vector>

#include "stegnav/core/json_fields.hpp"
#include "stegnav/mapping/grid_planner.hpp"

namespace stegnav::mapping {

// Identifies one frontier region across calls (see extract_frontiers).
struct FrontierId {
  int value = -1;
  bool operator==(const FrontierId& o) const { return value == o.value; }
  bool operator!=(const FrontierId& o) const { return value != o.value; }
  bool operator<(const FrontierId& o) const { return value < o.value; }
};

struct FrontierConfig {
  int min_cells = 20;           // regions opening onto fewer unexplored cells are dropped (step 4):
                                // 20 for GOAT-Bench, 10 for ObjectNav (HM3D), >= 1
  double max_span_deg = 150.0;  // a region spanning more around the agent is subdivided, in (0, 360]
  double gain_dilation_m = 1.0;  // gain = unexplored area within this distance of the region (in metres), in [0, 10]
  double approach_radius_m = 1.0;  // a reachable cell this close to the centre makes the region reachable
                                   // (in metres), in [0, 10]
  // a region keeps the id of the previous call's region whose centre is
  // nearest, when within this distance (in metres), in [0, 10]
  double id_match_distance_m = 1.0;
  // Throws stegnav::Error naming `where` and the field.
  void validate(const std::string& where) const;
  // The field list: read, written and compared through it (core/config_fields.hpp).
  template <typename Archive>
  void serialize(Archive* a) {
    a->field("min_cells", &min_cells);
    a->field("max_span_deg", &max_span_deg);
    a->field("gain_dilation_m", &gain_dilation_m);
    a->field("approach_radius_m", &approach_radius_m);
    a->field("id_match_distance_m", &id_match_distance_m);
  }
};

// Reads the fields of `fields` over the defaults; unknown keys are errors.
FrontierConfig read_frontier_config(JsonFields fields);

struct Frontier {
  FrontierId id;
  std::vector<CellIndex> cells;       // the region's frontier cells, in grid scan order
  CellIndex center_cell;              // region cell nearest to the centroid
  Vec2f center_xz_m = Vec2f::Zero();  // its centre (world x, z)
  int size_cells = 0;                 // cells.size()
  double span_deg = 0.0;              // angular extent around the agent (in degrees)
  double gain_m2 = 0.0;               // unexplored area within the dilation (in square metres)
  bool reachable = false;             // an approach cell exists
  std::optional<CellIndex> approach_cell;  // where the body goes to look past this frontier
  Vec2f approach_xz_m = Vec2f::Zero();     // its centre (world x, z), when reachable
  double path_cost_m = 0.0;           // path length from the agent to the approach cell; infinity when unreachable
};

// Per cell (OccupancyGrid2D::index order): 1 = frontier cell (step 1).
std::vector<std::uint8_t> frontier_cell_mask(const GridPlanner& planner);

// The frontier regions, ordered by their first cell in grid scan order
// (row-major). Ids: with no `previous`, 0, 1, 2, ... in that order; with the
// previous call's regions, a region takes the id of the nearest unclaimed
// previous region within id_match_distance_m (closest pairs first), the rest
// new ids above every previous one.
std::vector<Frontier> extract_frontiers(const GridPlanner& planner, const FrontierConfig& config,
                                        const std::vector<Frontier>& previous = {});

}  // namespace stegnav::mapping
