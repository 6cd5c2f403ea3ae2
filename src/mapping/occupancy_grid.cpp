#include "stegnav/mapping/occupancy_grid.hpp"

#include <algorithm>
#include <cmath>

namespace stegnav::mapping {

OccupancyGrid2D::OccupancyGrid2D(int cols, int rows, float resolution_m, float origin_x_m,
                                 float origin_z_m)
    : cols_(cols), rows_(rows), resolution_m_(resolution_m), origin_x_m_(origin_x_m),
      origin_z_m_(origin_z_m),
      cells_(static_cast<size_t>(std::max(cols, 0)) * std::max(rows, 0), Cell::unexplored) {
  STEGNAV_CHECK(cols >= 0 && rows >= 0, "negative occupancy grid size");
  STEGNAV_CHECK(resolution_m > 0.0f, "occupancy grid resolution must be positive");
}

CellIndex OccupancyGrid2D::cell_of(float x_m, float z_m) const {
  return CellIndex{static_cast<int>(std::floor((x_m - origin_x_m_) / resolution_m_)),
                   static_cast<int>(std::floor((z_m - origin_z_m_) / resolution_m_))};
}

Vec2f OccupancyGrid2D::center_xz(CellIndex c) const {
  return Vec2f(origin_x_m_ + (c.col + 0.5f) * resolution_m_, origin_z_m_ + (c.row + 0.5f) * resolution_m_);
}

size_t OccupancyGrid2D::count(Cell value) const {
  return static_cast<size_t>(std::count(cells_.begin(), cells_.end(), value));
}

}  // namespace stegnav::mapping
