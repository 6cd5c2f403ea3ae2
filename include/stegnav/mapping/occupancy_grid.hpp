#pragma once
// The agent's 2D map on the floor plane (x, z): each cell free, occupied or
// unexplored, for the height band the body moves in. Built from the agent's
// own depth frames (see occupancy_map.hpp); never from the simulator.
#include <cstdint>
#include <vector>

#include "stegnav/core/error.hpp"
#include "stegnav/core/geometry.hpp"

namespace stegnav::mapping {

enum class Cell : std::uint8_t { unexplored = 0, free = 1, occupied = 2 };

// Integer cell coordinates: column along +x, row along +z.
struct CellIndex {
  int col = 0;
  int row = 0;
  bool operator==(const CellIndex& o) const { return col == o.col && row == o.row; }
  bool operator!=(const CellIndex& o) const { return !(*this == o); }
};

// Column and row offsets of a cell's neighbours: the four edge neighbours
// first (k < 4), then the four diagonals.
inline constexpr int kNeighbourDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
inline constexpr int kNeighbourDz[8] = {0, 0, 1, -1, 1, -1, 1, -1};

class OccupancyGrid2D {
 public:
  OccupancyGrid2D() = default;
  // A grid of cols x rows cells, all unexplored; cell (0, 0) spans
  // [origin_x, origin_x + resolution) x [origin_z, origin_z + resolution).
  OccupancyGrid2D(int cols, int rows, float resolution_m, float origin_x_m, float origin_z_m);

  int cols() const { return cols_; }
  int rows() const { return rows_; }
  float resolution_m() const { return resolution_m_; }
  float origin_x_m() const { return origin_x_m_; }
  float origin_z_m() const { return origin_z_m_; }
  bool empty() const { return cells_.empty(); }

  bool contains(CellIndex c) const { return c.col >= 0 && c.row >= 0 && c.col < cols_ && c.row < rows_; }
  Cell at(CellIndex c) const { return cells_[index(c)]; }
  void set(CellIndex c, Cell value) { cells_[index(c)] = value; }
  // Linear index row * cols + col (checked).
  size_t index(CellIndex c) const {
    STEGNAV_CHECK(contains(c), "cell outside the occupancy grid");
    return static_cast<size_t>(c.row) * cols_ + c.col;
  }
  CellIndex cell_at(size_t index) const {
    return CellIndex{static_cast<int>(index % cols_), static_cast<int>(index / cols_)};
  }

  // The cell holding world point (x, z) (may lie outside the grid).
  CellIndex cell_of(float x_m, float z_m) const;
  CellIndex cell_of(const Vec3f& p) const { return cell_of(p.x(), p.z()); }
  // World (x, z) of a cell's centre.
  Vec2f center_xz(CellIndex c) const;

  const std::vector<Cell>& cells() const { return cells_; }
  std::vector<Cell>& cells() { return cells_; }
  size_t count(Cell value) const;

 private:
  int cols_ = 0;
  int rows_ = 0;
  float resolution_m_ = 0.1f;
  float origin_x_m_ = 0.0f;
  float origin_z_m_ = 0.0f;
  std::vector<Cell> cells_;
};

}  // namespace stegnav::mapping
