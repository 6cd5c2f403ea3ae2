#pragma once
// Small 2D grids for the mapping tests: 0.1 m cells, origin (0, 0).
#include <algorithm>

#include "stegnav/mapping/occupancy_grid.hpp"

namespace stegnav::mapping {

// A cols x rows grid, every cell `fill`.
inline OccupancyGrid2D filled(int cols, int rows, Cell fill = Cell::free) {
  OccupancyGrid2D grid(cols, rows, 0.1f, 0.0f, 0.0f);
  std::fill(grid.cells().begin(), grid.cells().end(), fill);
  return grid;
}

// Sets the cells of columns col0..col1 and rows row0..row1 (inclusive).
inline void set_block(OccupancyGrid2D* grid, int col0, int col1, int row0, int row1, Cell value) {
  for (int row = row0; row <= row1; ++row) {
    for (int col = col0; col <= col1; ++col) grid->set(CellIndex{col, row}, value);
  }
}

// The centre (x, z) of cell (col, row).
inline Vec2f center(int col, int row) { return Vec2f(0.1f * col + 0.05f, 0.1f * row + 0.05f); }

}  // namespace stegnav::mapping
