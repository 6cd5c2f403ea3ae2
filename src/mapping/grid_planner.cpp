#include "stegnav/mapping/grid_planner.hpp"

#include "stegnav/core/config_fields.hpp"

#include <algorithm>
#include <functional>
#include <queue>
#include <utility>

namespace stegnav::mapping {
namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();

}  // namespace

void GridPlannerConfig::validate(const std::string& where) const {
  const auto require = [&](bool ok, const char* field, double value, const char* requirement) {
    if (!ok) throw Error(cat(where, ": ", field, " = ", value, ": must be ", requirement));
  };
  require(agent_radius_m >= 0.0 && agent_radius_m <= 2.0, "agent_radius_m", agent_radius_m, "in [0, 2]");
  require(unexplored_cost_factor >= 1.0 && unexplored_cost_factor <= 100.0, "unexplored_cost_factor",
          unexplored_cost_factor, "in [1, 100]");
  require(start_search_radius_m >= 0.0 && start_search_radius_m <= 5.0, "start_search_radius_m",
          start_search_radius_m, "in [0, 5]");
}

GridPlannerConfig read_grid_planner_config(JsonFields fields) {
  GridPlannerConfig c;
  read_config_fields(&fields, &c);
  c.validate(fields.section());
  return c;
}

GridPlanner::GridPlanner(const OccupancyGrid2D& grid, const Vec2f& agent_xz_m, GridPlannerConfig config)
    : grid_(grid), config_(config), agent_xz_m_(agent_xz_m) {
  config_.validate("grid planner");
  inflate();
  find_start();
  run_dijkstra();
}

void GridPlanner::inflate() {
  const size_t n = grid_.cells().size();
  traversable_.assign(n, 0);
  for (size_t i = 0; i < n; ++i) {
    const Cell c = grid_.cells()[i];
    traversable_[i] = c == Cell::free || (config_.unexplored_traversable && c == Cell::unexplored);
  }
  // the disc of cells whose centre is closer than the radius to an occupied square
  const double r = grid_.resolution_m(), radius = config_.agent_radius_m;
  const int reach = static_cast<int>(std::ceil(radius / r)) + 1;
  std::vector<std::pair<int, int>> disc;
  for (int dz = -reach; dz <= reach; ++dz) {
    for (int dx = -reach; dx <= reach; ++dx) {
      const double ex = std::max(0.0, std::abs(dx) * r - 0.5 * r), ez = std::max(0.0, std::abs(dz) * r - 0.5 * r);
      if (std::hypot(ex, ez) < radius) disc.emplace_back(dx, dz);
    }
  }
  for (size_t i = 0; i < n; ++i) {
    if (grid_.cells()[i] != Cell::occupied) continue;
    const CellIndex o = grid_.cell_at(i);
    for (const auto& [dx, dz] : disc) {
      const CellIndex c{o.col + dx, o.row + dz};
      if (grid_.contains(c)) traversable_[grid_.index(c)] = 0;
    }
  }
}

void GridPlanner::find_start() {
  if (grid_.empty()) return;
  const CellIndex own = grid_.cell_of(agent_xz_m_.x(), agent_xz_m_.y());
  if (traversable(own)) {
    start_ = own;
    return;
  }
  // the nearest traversable cell within the search radius
  const double r = grid_.resolution_m();
  const int reach = static_cast<int>(std::ceil(config_.start_search_radius_m / r)) + 1;
  double best = config_.start_search_radius_m;
  for (int dz = -reach; dz <= reach; ++dz) {
    for (int dx = -reach; dx <= reach; ++dx) {
      const CellIndex c{own.col + dx, own.row + dz};
      if (!traversable(c)) continue;
      const double d = (grid_.center_xz(c) - agent_xz_m_).norm();
      if (d <= best) {
        best = d;
        start_ = c;
      }
    }
  }
}

void GridPlanner::run_dijkstra() {
  field_m_.assign(grid_.cells().size(), kInfinity);
  parent_.assign(grid_.cells().size(), -1);
  if (!start_) return;
  const float r = grid_.resolution_m(), diagonal = r * static_cast<float>(std::sqrt(2.0));
  const float unexplored_factor = static_cast<float>(config_.unexplored_cost_factor);
  using Entry = std::pair<float, std::int32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  const std::int32_t s = static_cast<std::int32_t>(grid_.index(*start_));
  field_m_[s] = 0.0f;
  open.emplace(0.0f, s);
  while (!open.empty()) {
    const auto [cost, i] = open.top();
    open.pop();
    if (cost > field_m_[i]) continue;  // a stale entry
    const CellIndex c = grid_.cell_at(static_cast<size_t>(i));
    for (int k = 0; k < 8; ++k) {
      const CellIndex nb{c.col + kNeighbourDx[k], c.row + kNeighbourDz[k]};
      if (!traversable(nb)) continue;
      // diagonals need both cells beside them
      if (k >= 4 && (!traversable(CellIndex{c.col + kNeighbourDx[k], c.row}) || !traversable(CellIndex{c.col, c.row + kNeighbourDz[k]}))) {
        continue;
      }
      const size_t j = grid_.index(nb);
      float step = k < 4 ? r : diagonal;
      if (grid_.cells()[j] == Cell::unexplored) step *= unexplored_factor;
      if (cost + step < field_m_[j]) {
        field_m_[j] = cost + step;
        parent_[j] = i;
        open.emplace(field_m_[j], static_cast<std::int32_t>(j));
      }
    }
  }
}

bool GridPlanner::line_of_sight(const Vec2f& a_xz_m, const Vec2f& b_xz_m, bool only_known_free) const {
  const auto ok = [&](int col, int row) {
    const CellIndex c{col, row};
    if (!traversable(c)) return false;
    return !only_known_free || grid_.at(c) == Cell::free;
  };
  // Amanatides-Woo traversal in cell units
  const double r = grid_.resolution_m();
  const double x0 = (a_xz_m.x() - grid_.origin_x_m()) / r, z0 = (a_xz_m.y() - grid_.origin_z_m()) / r;
  const double x1 = (b_xz_m.x() - grid_.origin_x_m()) / r, z1 = (b_xz_m.y() - grid_.origin_z_m()) / r;
  int col = static_cast<int>(std::floor(x0)), row = static_cast<int>(std::floor(z0));
  const int end_col = static_cast<int>(std::floor(x1)), end_row = static_cast<int>(std::floor(z1));
  const double dx = x1 - x0, dz = z1 - z0;
  const int step_col = dx > 0 ? 1 : -1, step_row = dz > 0 ? 1 : -1;
  const double inf = std::numeric_limits<double>::infinity();
  const double delta_x = dx != 0 ? std::abs(1.0 / dx) : inf, delta_z = dz != 0 ? std::abs(1.0 / dz) : inf;
  double t_x = dx > 0 ? (col + 1 - x0) / dx : dx < 0 ? (x0 - col) / -dx : inf;
  double t_z = dz > 0 ? (row + 1 - z0) / dz : dz < 0 ? (z0 - row) / -dz : inf;
  const int steps = std::abs(end_col - col) + std::abs(end_row - row);
  if (!ok(col, row)) return false;
  for (int n = 0; n < steps && (col != end_col || row != end_row); ++n) {
    constexpr double kCorner = 1e-9;
    if (std::abs(t_x - t_z) < kCorner) {
      // through a corner: both cells beside it must be fine
      if (!ok(col + step_col, row) || !ok(col, row + step_row)) return false;
      col += step_col;
      row += step_row;
      t_x += delta_x;
      t_z += delta_z;
      ++n;
    } else if (t_x < t_z) {
      col += step_col;
      t_x += delta_x;
    } else {
      row += step_row;
      t_z += delta_z;
    }
    if (!ok(col, row)) return false;
  }
  return ok(end_col, end_row);
}

std::vector<Vec2f> GridPlanner::path_to(CellIndex c) const {
  if (!reachable(c)) return {};
  // the grid path, start first
  std::vector<CellIndex> cells;
  for (std::int32_t i = static_cast<std::int32_t>(grid_.index(c)); i >= 0; i = parent_[i]) {
    cells.push_back(grid_.cell_at(static_cast<size_t>(i)));
  }
  std::reverse(cells.begin(), cells.end());
  const CellIndex own = grid_.cell_of(agent_xz_m_.x(), agent_xz_m_.y());
  std::vector<Vec2f> path{own == cells.front() ? agent_xz_m_ : grid_.center_xz(cells.front())};
  // string pulling: from each corner, on to the last cell still in sight
  Vec2f anchor = path.front();
  size_t anchor_index = 0;
  for (size_t i = 1; i < cells.size(); ++i) {
    const Vec2f p = grid_.center_xz(cells[i]);
    if (line_of_sight(anchor, p)) continue;
    if (anchor_index + 1 == i) {
      // not even the next cell is in sight (an unexplored step): take it as it is
      path.push_back(p);
      anchor = p;
      anchor_index = i;
      continue;
    }
    anchor = grid_.center_xz(cells[i - 1]);
    anchor_index = i - 1;
    path.push_back(anchor);
    --i;  // look again from the new corner
  }
  if (cells.size() > 1 && anchor_index + 1 != cells.size()) path.push_back(grid_.center_xz(cells.back()));
  refine(&path);
  return path;
}

void GridPlanner::refine(std::vector<Vec2f>* path) const {
  // each corner slides to a neighbouring cell centre while that shortens the
  // polyline (or is dropped when its neighbours see each other)
  std::vector<Vec2f>& p = *path;
  constexpr int kPasses = 16;
  for (int pass = 0; pass < kPasses; ++pass) {
    bool improved = false;
    for (size_t i = 1; i + 1 < p.size(); ++i) {
      if (line_of_sight(p[i - 1], p[i + 1])) {
        p.erase(p.begin() + static_cast<std::ptrdiff_t>(i));
        --i;
        improved = true;
        continue;
      }
      const CellIndex c = grid_.cell_of(p[i].x(), p[i].y());
      double best = (p[i] - p[i - 1]).norm() + (p[i + 1] - p[i]).norm();
      for (int k = 0; k < 8; ++k) {
        const CellIndex nb{c.col + kNeighbourDx[k], c.row + kNeighbourDz[k]};
        if (!traversable(nb) || grid_.at(nb) != Cell::free) continue;
        const Vec2f q = grid_.center_xz(nb);
        const double length = (q - p[i - 1]).norm() + (p[i + 1] - q).norm();
        if (length < best - 1e-6 && line_of_sight(p[i - 1], q) && line_of_sight(q, p[i + 1])) {
          best = length;
          p[i] = q;
          improved = true;
        }
      }
    }
    if (!improved) return;
  }
}

std::optional<double> GridPlanner::path_cost_m(CellIndex c) const {
  const std::vector<Vec2f> path = path_to(c);
  if (path.empty()) return std::nullopt;
  double length = 0.0;
  for (size_t i = 1; i < path.size(); ++i) {
    const CellIndex to = grid_.cell_of(path[i].x(), path[i].y());
    const double weight = grid_.at(to) == Cell::unexplored ? config_.unexplored_cost_factor : 1.0;
    length += weight * (path[i] - path[i - 1]).norm();
  }
  return length;
}

std::optional<CellIndex> GridPlanner::nearest_reachable_cell(const Vec2f& point_xz_m, double max_distance_m) const {
  if (grid_.empty()) return std::nullopt;
  // the cells to scan: a box around the point, or the whole grid
  int col_lo = 0, col_hi = grid_.cols() - 1, row_lo = 0, row_hi = grid_.rows() - 1;
  if (std::isfinite(max_distance_m)) {
    const CellIndex c = grid_.cell_of(point_xz_m.x(), point_xz_m.y());
    const int reach = static_cast<int>(std::ceil(max_distance_m / grid_.resolution_m())) + 1;
    col_lo = std::max(col_lo, c.col - reach);
    col_hi = std::min(col_hi, c.col + reach);
    row_lo = std::max(row_lo, c.row - reach);
    row_hi = std::min(row_hi, c.row + reach);
  }
  std::optional<CellIndex> best;
  double best_d = max_distance_m;
  for (int row = row_lo; row <= row_hi; ++row) {
    for (int col = col_lo; col <= col_hi; ++col) {
      const CellIndex c{col, row};
      if (!std::isfinite(field_m_[grid_.index(c)])) continue;
      const double d = (grid_.center_xz(c) - point_xz_m).norm();
      if (d <= best_d) {
        best_d = d;
        best = c;
      }
    }
  }
  return best;
}

std::vector<std::uint8_t> GridPlanner::island_mask() const {
  std::vector<std::uint8_t> mask(field_m_.size(), 0);
  for (size_t i = 0; i < field_m_.size(); ++i) mask[i] = std::isfinite(field_m_[i]) ? 1 : 0;
  return mask;
}

}  // namespace stegnav::mapping
