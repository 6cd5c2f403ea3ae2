// The navmesh's polygons: islands (connected parts), areas, disabled
// zero-area polygons, as habitat-sim's initNavQuery computes them.
#include "stegnav/sim/navmesh.hpp"

#include <DetourNavMesh.h>

#include <algorithm>
#include <numeric>

#include "navmesh_detour.hpp"
#include "navmesh_polygons.hpp"

namespace stegnav::sim {

using namespace navmesh_detail;

NavMesh::~NavMesh() { dtFreeNavMesh(mesh_); }

double NavMesh::navigable_area_m2() const {
  double area = 0.0;
  for (const NavIsland& island : islands_) area += island.area_m2;
  return area;
}

size_t NavMesh::data_bytes() const {
  size_t bytes = 0;
  const dtNavMesh& mesh = *mesh_;
  for (int t = 0; t < mesh.getMaxTiles(); ++t) {
    const dtMeshTile* tile = mesh.getTile(t);
    if (tile != nullptr && tile->header != nullptr && tile->dataSize > 0) bytes += static_cast<size_t>(tile->dataSize);
  }
  return bytes;
}

void NavMesh::index_polygons() {
  const PolygonIndex index(*mesh_);
  const size_t count = index.polygon_count();
  // connected components over the links between walkable polygons
  std::vector<int> component(count, -1);
  std::vector<size_t> stack;
  int components = 0;
  for (size_t start = 0; start < count; ++start) {
    if (component[start] >= 0 || !index.walkable(start)) continue;
    component[start] = components;
    stack.assign(1, start);
    while (!stack.empty()) {
      const size_t p = stack.back();
      stack.pop_back();
      index.for_each_neighbour(p, [&](size_t q) {
        if (component[q] >= 0 || !index.walkable(q)) return;
        component[q] = components;
        stack.push_back(q);
      });
    }
    ++components;
  }
  // areas and bounds per component; then zero-area polygons disabled
  std::vector<NavIsland> parts(static_cast<size_t>(components));
  std::vector<double> area_of(count, 0.0);
  for (size_t p = 0; p < count; ++p) {
    if (component[p] < 0) continue;
    NavIsland& island = parts[static_cast<size_t>(component[p])];
    const double area = area_of[p] = index.area_m2(p);
    island.area_m2 += area;
    index.for_each_vertex(p, [&](const Vec3f& v) { island.bounds_m.extend(v); });
    bounds_m_.extend(island.bounds_m);
    if (area < 1e-5) mesh_->setPolyFlags(index.ref(p), kPolyFlagDisabled);
  }
  // islands numbered by area, largest first
  std::vector<int> order(static_cast<size_t>(components));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return parts[static_cast<size_t>(a)].area_m2 > parts[static_cast<size_t>(b)].area_m2; });
  std::vector<int> rank(static_cast<size_t>(components));
  islands_.clear();
  for (size_t r = 0; r < order.size(); ++r) {
    rank[static_cast<size_t>(order[r])] = static_cast<int>(r);
    islands_.push_back(parts[static_cast<size_t>(order[r])]);
  }
  poly_island_.assign(count, -1);
  for (size_t p = 0; p < count; ++p) {
    if (component[p] >= 0) poly_island_[p] = rank[static_cast<size_t>(component[p])];
  }
  polygon_offsets_ = index.offsets();
  // the areas to draw random points by (walkable polygons only)
  area_cdf_.clear();
  island_area_cdf_.assign(islands_.size(), {});
  for (size_t p = 0; p < count; ++p) {
    if (poly_island_[p] < 0 || !index.walkable(p)) continue;
    const double area = area_of[p];
    if (area <= 0.0) continue;
    area_cdf_.emplace_back(p, area + (area_cdf_.empty() ? 0.0 : area_cdf_.back().second));
    auto& cdf = island_area_cdf_[static_cast<size_t>(poly_island_[p])];
    cdf.emplace_back(p, area + (cdf.empty() ? 0.0 : cdf.back().second));
  }
}

int NavMesh::island_of_ref(std::uint32_t ref) const {
  const std::optional<size_t> p = PolygonIndex::global_index(*mesh_, polygon_offsets_, ref);
  return p ? poly_island_[*p] : -1;
}

}  // namespace stegnav::sim
