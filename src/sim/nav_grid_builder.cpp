// NavGrid::build: floors by ray casting (nav_floor_scan.cpp), then obstacles
// (erosion of the standable floor by the agent's radius and a wall probe of
// its cylinder), then links between neighbouring cells and islands.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "embree_scene.hpp"
#include "nav_floor_scan.hpp"
#include "stegnav/sim/nav_grid.hpp"

namespace stegnav::sim {

class NavGridBuilder {
 public:
  NavGridBuilder(const RayCaster& caster, const NavGridConfig& config) : caster_(caster), config_(config) {}

  NavGrid build() {
    config_.validate();
    scan_ = make_floor_grid(caster_.scene(), config_);
    scan_floors(caster_, config_, &scan_);
    keep_ = find_clear_floors();
    NavGrid grid;
    grid.config_ = config_;
    grid.scene_name_ = caster_.scene().name.empty() ? caster_.scene().mesh_path : caster_.scene().name;
    grid.size_x_ = scan_.size_x;
    grid.size_z_ = scan_.size_z;
    grid.origin_xz_ = scan_.origin_xz_m;
    make_nodes(&grid);
    if (grid.node_count() == 0) {
      throw Error(cat(grid.scene_name_, ": no navigable floor (", grid.size_x_, " x ", grid.size_z_, " cells of ",
                      config_.cell_size_m, " m; agent radius ", config_.agent_radius_m, " m, height ",
                      config_.agent_height_m, " m)"));
    }
    link_nodes(&grid);
    find_islands(&grid);
    return grid;
  }

 private:
  // Index of the floor in column (x, z) within max_climb_m of height_m, or -1.
  std::int32_t floor_near(int x, int z, float height_m) const {
    if (x < 0 || z < 0 || x >= scan_.size_x || z >= scan_.size_z) return -1;
    const size_t c = static_cast<size_t>(z) * scan_.size_x + x;
    for (std::int32_t i = scan_.column_first[c]; i < scan_.column_first[c + 1]; ++i) {
      if (std::abs(scan_.heights_m[i] - height_m) <= config_.max_climb_m + 1e-6) return i;
    }
    return -1;
  }

  // A floor is kept when every column whose centre is within the agent's
  // radius has a standable floor within the climb of it (no table top, wall
  // or drop under the disk), and the cylinder probe finds no wall.
  std::vector<std::uint8_t> find_clear_floors() const {
    const int reach = static_cast<int>(std::floor(config_.agent_radius_m / config_.cell_size_m + 1e-9));
    std::vector<std::pair<int, int>> disk;
    for (int dz = -reach; dz <= reach; ++dz) {
      for (int dx = -reach; dx <= reach; ++dx) {
        const double d_m = std::hypot(dx, dz) * config_.cell_size_m;
        if ((dx != 0 || dz != 0) && d_m <= config_.agent_radius_m + 1e-9) disk.emplace_back(dx, dz);
      }
    }
    std::vector<std::uint8_t> keep(scan_.heights_m.size(), 0);
    tbb::parallel_for(tbb::blocked_range<int>(0, scan_.size_z), [&](const tbb::blocked_range<int>& rows) {
      set_ftz_daz();
      for (int z = rows.begin(); z != rows.end(); ++z) {
        for (int x = 0; x < scan_.size_x; ++x) {
          const size_t c = static_cast<size_t>(z) * scan_.size_x + x;
          for (std::int32_t i = scan_.column_first[c]; i < scan_.column_first[c + 1]; ++i) {
            const float h = scan_.heights_m[i];
            bool clear = true;
            for (const auto& [dx, dz] : disk) {
              if (floor_near(x + dx, z + dz, h) < 0) {
                clear = false;
                break;
              }
            }
            if (clear) clear = cylinder_clear(caster_, config_, column_sample_point(scan_, config_, x, z, h));
            keep[i] = clear ? 1 : 0;
          }
        }
      }
    });
    return keep;
  }

  void make_nodes(NavGrid* grid) const {
    const size_t columns = static_cast<size_t>(scan_.size_x) * scan_.size_z;
    grid->column_first_.assign(columns + 1, 0);
    for (size_t c = 0; c < columns; ++c) {
      std::int32_t count = 0;
      for (std::int32_t i = scan_.column_first[c]; i < scan_.column_first[c + 1]; ++i) {
        if (!keep_[i]) continue;
        grid->node_height_m_.push_back(scan_.heights_m[i]);
        grid->node_column_.push_back(static_cast<std::int32_t>(c));
        ++count;
      }
      grid->column_first_[c + 1] = grid->column_first_[c] + count;
    }
  }

  // Node in column (x, z) within max_climb_m of height_m, or kNoNavNode.
  static NavNodeId node_near(const NavGrid& grid, int x, int z, float height_m) {
    if (x < 0 || z < 0 || x >= grid.size_x_ || z >= grid.size_z_) return kNoNavNode;
    const auto [first, last] = grid.column_nodes(x, z);
    for (NavNodeId n = first; n < last; ++n) {
      if (std::abs(grid.node_height_m_[n] - height_m) <= grid.config_.max_climb_m + 1e-6) return n;
    }
    return kNoNavNode;
  }

  // axis links by height difference; a diagonal when both axis neighbours
  // are linked and both link on to the same diagonal node
  static void link_nodes(NavGrid* grid) {
    const auto count = static_cast<NavNodeId>(grid->node_count());
    grid->node_links_.assign(count, 0);
    for (NavNodeId n = 0; n < count; ++n) {
      for (int k = 0; k < 4; ++k) {
        const NavNodeId other = node_near(*grid, grid->column_x(n) + NavGrid::kNeighborDx[k],
                                          grid->column_z(n) + NavGrid::kNeighborDz[k], grid->node_height_m_[n]);
        if (other != kNoNavNode) grid->node_links_[n] |= static_cast<std::uint8_t>(1u << k);
      }
    }
    for (NavNodeId n = 0; n < count; ++n) {
      for (int k = 4; k < 8; ++k) {
        const int dx = NavGrid::kNeighborDx[k], dz = NavGrid::kNeighborDz[k];
        const int kx = dx > 0 ? 0 : 1, kz = dz > 0 ? 2 : 3;
        const NavNodeId a = grid->neighbor(n, kx), b = grid->neighbor(n, kz);
        if (a == kNoNavNode || b == kNoNavNode) continue;
        const NavNodeId via_a = grid->neighbor(a, kz), via_b = grid->neighbor(b, kx);
        const NavNodeId diagonal = node_near(*grid, grid->column_x(n) + dx, grid->column_z(n) + dz,
                                             grid->node_height_m_[n]);
        if (diagonal != kNoNavNode && via_a == diagonal && via_b == diagonal) {
          grid->node_links_[n] |= static_cast<std::uint8_t>(1u << k);
        }
      }
    }
  }

  // connected components, renumbered by size (largest first, ties by the
  // lowest node id) so island 0 is the main floor
  static void find_islands(NavGrid* grid) {
    const auto count = static_cast<NavNodeId>(grid->node_count());
    std::vector<std::int32_t> component(count, -1);
    std::vector<size_t> sizes;
    std::vector<NavNodeId> stack;
    for (NavNodeId seed = 0; seed < count; ++seed) {
      if (component[seed] >= 0) continue;
      const auto id = static_cast<std::int32_t>(sizes.size());
      sizes.push_back(0);
      component[seed] = id;
      stack.push_back(seed);
      while (!stack.empty()) {
        const NavNodeId n = stack.back();
        stack.pop_back();
        ++sizes[id];
        for (int k = 0; k < 8; ++k) {
          const NavNodeId other = grid->neighbor(n, k);
          if (other != kNoNavNode && component[other] < 0) {
            component[other] = id;
            stack.push_back(other);
          }
        }
      }
    }
    std::vector<std::int32_t> order(sizes.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::int32_t a, std::int32_t b) { return sizes[a] > sizes[b]; });
    std::vector<std::int32_t> rank(sizes.size());
    grid->island_size_.resize(sizes.size());
    for (size_t r = 0; r < order.size(); ++r) {
      rank[order[r]] = static_cast<std::int32_t>(r);
      grid->island_size_[r] = sizes[order[r]];
    }
    grid->node_island_.resize(count);
    for (NavNodeId n = 0; n < count; ++n) grid->node_island_[n] = rank[component[n]];
    grid->island_count_ = static_cast<int>(sizes.size());
  }

  const RayCaster& caster_;
  NavGridConfig config_;
  FloorScan scan_;
  std::vector<std::uint8_t> keep_;
};

NavGrid NavGrid::build(const RayCaster& caster, const NavGridConfig& config) {
  return NavGridBuilder(caster, config).build();
}

}  // namespace stegnav::sim
