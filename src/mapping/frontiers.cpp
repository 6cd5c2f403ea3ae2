#include "stegnav/mapping/frontiers.hpp"

#include "stegnav/core/config_fields.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace stegnav::mapping {
namespace {


// 8-connected components of the cells with mask[i] == label; each component
// in scan order, components ordered by their first cell.
std::vector<std::vector<CellIndex>> labelled_components(const OccupancyGrid2D& grid, const std::vector<int>& mask, int label) {
  std::vector<std::vector<CellIndex>> out;
  std::vector<std::uint8_t> seen(mask.size(), 0);
  std::vector<CellIndex> stack;
  for (size_t i = 0; i < mask.size(); ++i) {
    if (mask[i] != label || seen[i]) continue;
    std::vector<CellIndex> component;
    seen[i] = 1;
    stack.push_back(grid.cell_at(i));
    while (!stack.empty()) {
      const CellIndex c = stack.back();
      stack.pop_back();
      component.push_back(c);
      for (int k = 0; k < 8; ++k) {
        const CellIndex nb{c.col + kNeighbourDx[k], c.row + kNeighbourDz[k]};
        if (!grid.contains(nb)) continue;
        const size_t j = grid.index(nb);
        if (mask[j] != label || seen[j]) continue;
        seen[j] = 1;
        stack.push_back(nb);
      }
    }
    std::sort(component.begin(), component.end(), [&](CellIndex a, CellIndex b) {
      return grid.index(a) < grid.index(b);
    });
    out.push_back(std::move(component));
  }
  return out;
}

double angle_deg(const OccupancyGrid2D& grid, CellIndex c, const Vec2f& from) {
  const Vec2f d = grid.center_xz(c) - from;
  return rad_to_deg(std::atan2(d.y(), d.x()));  // in (-180, 180]
}

// Angular extent of the cells around `from` (360 minus the largest empty
// gap) and the angle where it starts.
std::pair<double, double> angular_extent(const OccupancyGrid2D& grid, const std::vector<CellIndex>& cells,
                                         const Vec2f& from) {
  std::vector<double> angles;
  angles.reserve(cells.size());
  for (const CellIndex& c : cells) angles.push_back(angle_deg(grid, c, from));
  std::sort(angles.begin(), angles.end());
  double gap = angles.front() + 360.0 - angles.back(), start = angles.front();
  for (size_t i = 1; i < angles.size(); ++i) {
    if (angles[i] - angles[i - 1] > gap) {
      gap = angles[i] - angles[i - 1];
      start = angles[i];
    }
  }
  return {360.0 - gap, start};
}

// Splits a region spanning more than max_span_deg into equal angular sectors,
// each re-clustered 8-connected.
std::vector<std::vector<CellIndex>> split_by_angle(const OccupancyGrid2D& grid, std::vector<CellIndex> region,
                                                   const Vec2f& from, double max_span_deg) {
  const auto [extent, start] = angular_extent(grid, region, from);
  if (extent <= max_span_deg) return {std::move(region)};
  const int sectors = static_cast<int>(std::ceil(extent / max_span_deg - 1e-9));
  const double width = extent / sectors;
  std::vector<int> label(grid.cells().size(), -1);
  for (const CellIndex& c : region) {
    const double offset = std::fmod(angle_deg(grid, c, from) - start + 720.0, 360.0);
    label[grid.index(c)] = std::min(sectors - 1, static_cast<int>(offset / width));
  }
  std::vector<std::vector<CellIndex>> out;
  for (int s = 0; s < sectors; ++s) {
    for (std::vector<CellIndex>& part : labelled_components(grid, label, s)) out.push_back(std::move(part));
  }
  return out;
}

// A local window over the cells' bounding box, grown by the dilation and
// one cell more on each side (so the cells' own 4-neighbours are inside it
// even with no dilation), with the offsets of a disc of `dilation_m`
// (cell-centre distance) to stamp into it.
struct DilationWindow {
  int col_lo = 0, row_lo = 0, w = 0, h = 0;
  std::vector<std::pair<int, int>> disc;

  DilationWindow(const OccupancyGrid2D& grid, const std::vector<CellIndex>& cells, double dilation_m) {
    const double r = grid.resolution_m();
    const int reach = static_cast<int>(std::floor(dilation_m / r + 1e-4));  // r is a float: 0.1f
    const int margin = reach + 1;
    int col_hi = cells.front().col, row_hi = cells.front().row;
    col_lo = col_hi;
    row_lo = row_hi;
    for (const CellIndex& c : cells) {
      col_lo = std::min(col_lo, c.col);
      col_hi = std::max(col_hi, c.col);
      row_lo = std::min(row_lo, c.row);
      row_hi = std::max(row_hi, c.row);
    }
    col_lo -= margin;
    row_lo -= margin;
    w = col_hi + margin - col_lo + 1;
    h = row_hi + margin - row_lo + 1;
    for (int dz = -reach; dz <= reach; ++dz) {
      for (int dx = -reach; dx <= reach; ++dx) {
        if (std::hypot(dx, dz) * r <= dilation_m + 1e-4 * r) disc.emplace_back(dx, dz);
      }
    }
  }
  bool contains(CellIndex c) const {
    return c.col >= col_lo && c.row >= row_lo && c.col < col_lo + w && c.row < row_lo + h;
  }
  size_t local(CellIndex c) const { return static_cast<size_t>(c.row - row_lo) * w + (c.col - col_lo); }
  size_t size() const { return static_cast<size_t>(w) * h; }
};

bool unexplored_or_outside(const OccupancyGrid2D& grid, CellIndex c) {
  return !grid.contains(c) || grid.at(c) == Cell::unexplored;
}

// What lies unexplored around a region, from one stamping of the dilation
// (cells outside the grid count as unexplored):
//  - within: the unexplored cells within `dilation_m` (cell-centre
//    distance) of any of its cells; times r^2, the region's gain;
//  - opening: those of them its cells reach through unexplored cells
//    (4-connected), so unexplored space behind a wall beside the region does
//    not count. This is what 3D-Mem's frontier size counts (the unexplored
//    cells of the frontier area), and what min_cells is compared with: a
//    doorway onto an unseen room passes, a speck left unseen between two
//    rays does not.
struct UnexploredAround {
  int within = 0;
  int opening = 0;
};

UnexploredAround unexplored_around(const OccupancyGrid2D& grid, const std::vector<CellIndex>& cells,
                                   double dilation_m) {
  const DilationWindow window(grid, cells, dilation_m);
  UnexploredAround out;
  // 1: unexplored and within the dilation; 2: reached
  std::vector<std::uint8_t> state(window.size(), 0);
  for (const CellIndex& c : cells) {
    for (const auto& [dx, dz] : window.disc) {
      const CellIndex d{c.col + dx, c.row + dz};
      std::uint8_t& s = state[window.local(d)];
      if (s == 0 && unexplored_or_outside(grid, d)) s = 1, ++out.within;
    }
  }
  std::vector<CellIndex> stack;
  const auto reach_from = [&](CellIndex c) {
    for (int k = 0; k < 4; ++k) {
      const CellIndex nb{c.col + kNeighbourDx[k], c.row + kNeighbourDz[k]};
      if (window.contains(nb) && state[window.local(nb)] == 1) state[window.local(nb)] = 2, stack.push_back(nb);
    }
  };
  for (const CellIndex& c : cells) reach_from(c);
  while (!stack.empty()) {
    const CellIndex c = stack.back();
    stack.pop_back();
    ++out.opening;
    reach_from(c);
  }
  return out;
}

// Ids from the previous call's regions: closest centre pairs first.
void assign_ids(std::vector<Frontier>* regions, const std::vector<Frontier>& previous, double match_m) {
  int next = 0;
  for (const Frontier& p : previous) next = std::max(next, p.id.value + 1);
  std::vector<std::tuple<double, size_t, size_t>> pairs;
  for (size_t i = 0; i < regions->size(); ++i) {
    for (size_t j = 0; j < previous.size(); ++j) {
      const double d = ((*regions)[i].center_xz_m - previous[j].center_xz_m).norm();
      if (d <= match_m) pairs.emplace_back(d, i, j);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<std::uint8_t> region_done(regions->size(), 0), previous_done(previous.size(), 0);
  for (const auto& [d, i, j] : pairs) {
    if (region_done[i] || previous_done[j]) continue;
    (*regions)[i].id = previous[j].id;
    region_done[i] = previous_done[j] = 1;
  }
  for (size_t i = 0; i < regions->size(); ++i) {
    if (!region_done[i]) (*regions)[i].id = FrontierId{next++};
  }
}

}  // namespace

void FrontierConfig::validate(const std::string& where) const {
  const auto require = [&](bool ok, const char* field, double value, const char* requirement) {
    if (!ok) throw Error(cat(where, ": ", field, " = ", value, ": must be ", requirement));
  };
  require(min_cells >= 1, "min_cells", min_cells, ">= 1");
  require(max_span_deg > 0.0 && max_span_deg <= 360.0, "max_span_deg", max_span_deg, "in (0, 360]");
  require(gain_dilation_m >= 0.0 && gain_dilation_m <= 10.0, "gain_dilation_m", gain_dilation_m, "in [0, 10]");
  require(approach_radius_m >= 0.0 && approach_radius_m <= 10.0, "approach_radius_m", approach_radius_m,
          "in [0, 10]");
  require(id_match_distance_m >= 0.0 && id_match_distance_m <= 10.0, "id_match_distance_m", id_match_distance_m,
          "in [0, 10]");
}

FrontierConfig read_frontier_config(JsonFields fields) {
  FrontierConfig c;
  read_config_fields(&fields, &c);
  c.validate(fields.section());
  return c;
}

std::vector<std::uint8_t> frontier_cell_mask(const GridPlanner& planner) {
  const OccupancyGrid2D& grid = planner.grid();
  std::vector<std::uint8_t> mask(grid.cells().size(), 0);
  // the agent-connected free space: free cells 8-connected to the island
  std::vector<std::uint8_t> connected = planner.island_mask();
  std::vector<CellIndex> stack;
  for (size_t i = 0; i < connected.size(); ++i) {
    if (connected[i]) stack.push_back(grid.cell_at(i));
  }
  while (!stack.empty()) {
    const CellIndex c = stack.back();
    stack.pop_back();
    for (int k = 0; k < 8; ++k) {
      const CellIndex nb{c.col + kNeighbourDx[k], c.row + kNeighbourDz[k]};
      if (!grid.contains(nb) || grid.at(nb) != Cell::free) continue;
      const size_t j = grid.index(nb);
      if (connected[j]) continue;
      connected[j] = 1;
      stack.push_back(nb);
    }
  }
  // free and connected, with a 4-neighbour unexplored
  for (size_t i = 0; i < mask.size(); ++i) {
    if (!connected[i] || grid.cells()[i] != Cell::free) continue;
    const CellIndex c = grid.cell_at(i);
    for (int k = 0; k < 4; ++k) {
      const CellIndex nb{c.col + kNeighbourDx[k], c.row + kNeighbourDz[k]};
      if (!grid.contains(nb) || grid.at(nb) == Cell::unexplored) {
        mask[i] = 1;
        break;
      }
    }
  }
  return mask;
}

std::vector<Frontier> extract_frontiers(const GridPlanner& planner, const FrontierConfig& config,
                                        const std::vector<Frontier>& previous) {
  config.validate("frontiers");
  const OccupancyGrid2D& grid = planner.grid();
  const std::vector<std::uint8_t> mask = frontier_cell_mask(planner);
  const std::vector<int> label(mask.begin(), mask.end());
  const Vec2f agent = planner.agent_xz_m();

  // clusters, cut by angle, filtered by size
  std::vector<std::pair<std::vector<CellIndex>, UnexploredAround>> regions;
  for (std::vector<CellIndex>& cluster : labelled_components(grid, label, 1)) {
    for (std::vector<CellIndex>& part : split_by_angle(grid, std::move(cluster), agent, config.max_span_deg)) {
      const UnexploredAround around = unexplored_around(grid, part, config.gain_dilation_m);
      if (around.opening >= config.min_cells) regions.emplace_back(std::move(part), around);
    }
  }
  std::sort(regions.begin(), regions.end(), [&](const auto& a, const auto& b) {
    return grid.index(a.first.front()) < grid.index(b.first.front());
  });

  const double r = grid.resolution_m();
  std::vector<Frontier> out;
  for (auto& [cells, around] : regions) {
    Frontier f;
    // centre: the region cell nearest to the centroid
    Vec2f centroid = Vec2f::Zero();
    for (const CellIndex& c : cells) centroid += grid.center_xz(c);
    centroid /= static_cast<float>(cells.size());
    f.center_cell = *std::min_element(cells.begin(), cells.end(), [&](CellIndex a, CellIndex b) {
      return (grid.center_xz(a) - centroid).squaredNorm() < (grid.center_xz(b) - centroid).squaredNorm();
    });
    f.center_xz_m = grid.center_xz(f.center_cell);
    f.size_cells = static_cast<int>(cells.size());
    f.span_deg = angular_extent(grid, cells, agent).first;
    f.gain_m2 = around.within * r * r;
    // reachability through the nearest reachable cell to the centre
    f.approach_cell = planner.nearest_reachable_cell(f.center_xz_m, config.approach_radius_m);
    f.reachable = f.approach_cell.has_value();
    f.path_cost_m = std::numeric_limits<double>::infinity();
    if (f.reachable) {
      f.approach_xz_m = grid.center_xz(*f.approach_cell);
      f.path_cost_m = planner.path_cost_m(*f.approach_cell).value_or(f.path_cost_m);
    }
    f.cells = std::move(cells);
    out.push_back(std::move(f));
  }
  assign_ids(&out, previous, config.id_match_distance_m);
  return out;
}

}  // namespace stegnav::mapping
