#pragma once
// Private to OccupancyMap: the column cache beside its octree. Over a box of
// octree keys that grows as the map does, it keeps
//   per voxel column (x, z keys): the 2D state for the last band asked for,
//     whether the body stood there, and whether it changed since;
//   per voxel (x, y, z keys): a copy of the octree leaf's log-odds (NaN =
//     never inserted) and this frame's marks (ray end, crossed by a ray).
// With it, grid() reads no octree node, a frame's rays are deduplicated
// without hash sets, and updates OctoMap would drop (a voxel clamped at its
// bound) are skipped without the search OctoMap makes to find that out.
// No OctoMap type here: keys are plain ints.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "stegnav/mapping/occupancy_grid.hpp"

namespace stegnav::mapping {

// An inclusive box of octree keys; y_lo > y_hi asks for no voxel layer.
struct KeyBox {
  int x_lo = 0, x_hi = -1;
  int y_lo = 0, y_hi = -1;
  int z_lo = 0, z_hi = -1;
  bool empty_xz() const { return x_lo > x_hi || z_lo > z_hi; }
  void extend(int kx, int ky, int kz);
};

// The voxel layers of the height band above one floor (octree y keys).
struct Band {
  int floor_lo = 0;     // lowest floor-layer key (the voxel holding floor_y - r)
  int obstacle_lo = 0;  // lowest obstacle key (the voxel holding floor_y + min_obstacle_height)
  int top = -1;         // highest obstacle key (the voxel holding floor_y + agent_height)
  bool operator==(const Band& o) const {
    return floor_lo == o.floor_lo && obstacle_lo == o.obstacle_lo && top == o.top;
  }
  bool operator!=(const Band& o) const { return !(*this == o); }
};

// Marks a voxel can carry within one frame (see begin_frame()).
constexpr std::uint32_t kMarkOccupiedEnd = 1;  // a ray ending inside the slab was cast to it
constexpr std::uint32_t kMarkFreeEnd = 2;      // a ray ending at max range or the slab face was cast to it
constexpr std::uint32_t kMarkCrossed = 4;      // a cast ray crossed it (queued as free)

class ColumnCache {
 public:
  // Grows the box to hold `box` (and its y range, if any); keeps every value.
  void ensure(const KeyBox& box);
  bool contains(int kx, int ky, int kz) const {
    return kx >= x0_ && kx < x0_ + cols_ && kz >= z0_ && kz < z0_ + rows_ && ky >= y0_ && ky < y0_ + layers_;
  }
  // Linear indices; the key must lie inside the box.
  size_t column(int kx, int kz) const { return static_cast<size_t>(kz - z0_) * cols_ + (kx - x0_); }
  size_t voxel(int kx, int ky, int kz) const { return column(kx, kz) * layers_ + (ky - y0_); }
  size_t column_of_voxel(size_t voxel) const { return voxel / layers_; }

  // The octree leaf's log-odds, NaN for a voxel never inserted.
  float& log_odds(size_t voxel) { return log_odds_[voxel]; }

  // Starts a frame: every voxel's marks read 0 again.
  void begin_frame();
  std::uint32_t marks(size_t voxel) const {
    return (stamps_[voxel] >> kMarkBits) == frame_ ? stamps_[voxel] & kMarkMask : 0u;
  }
  void add_marks(size_t voxel, std::uint32_t marks) {
    stamps_[voxel] = (frame_ << kMarkBits) | this->marks(voxel) | marks;
  }

  // The column's state must be recomputed at the next refresh().
  void touch(size_t column);
  void set_footprint(size_t column);

  // Recomputes the touched columns (every column when `band` differs from
  // the last refresh's) with a voxel occupied at log-odds >= occupied_log_odds.
  void refresh(const Band& band, float occupied_log_odds);

  int x0() const { return x0_; }
  int z0() const { return z0_; }
  int cols() const { return cols_; }
  int rows() const { return rows_; }
  // The column states of the last refresh(), row-major over (z, x).
  const std::vector<Cell>& states() const { return state_; }

 private:
  static constexpr std::uint32_t kMarkBits = 3;
  static constexpr std::uint32_t kMarkMask = (1u << kMarkBits) - 1;

  Cell column_state(size_t column, const Band& band, float occupied_log_odds) const;

  // the box: x keys [x0, x0 + cols), z keys [z0, z0 + rows), y keys [y0, y0 + layers)
  int x0_ = 0, z0_ = 0, y0_ = 0, cols_ = 0, rows_ = 0, layers_ = 0;
  std::vector<Cell> state_;            // per column
  std::vector<std::uint8_t> flags_;    // per column: kDirty, kFootprint
  std::vector<std::int32_t> dirty_;    // columns with kDirty set
  std::vector<float> log_odds_;        // per voxel, column-major: column * layers + (y - y0)
  std::vector<std::uint32_t> stamps_;  // per voxel: frame << kMarkBits | marks
  std::uint32_t frame_ = 0;
  Band band_{0, 0, -1};                // the band of the last refresh()
};

}  // namespace stegnav::mapping
