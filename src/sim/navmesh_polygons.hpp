#pragma once
// The polygons of a Detour navmesh numbered 0.. across its tiles (tile by
// tile, in tile-slot order), with their links, vertices, detail triangles
// and areas (private to src/sim).
#include <DetourNavMesh.h>

#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include "navmesh_detour.hpp"

namespace stegnav::sim::navmesh_detail {

class PolygonIndex {
 public:
  explicit PolygonIndex(const dtNavMesh& mesh) : mesh_(mesh) {
    offsets_.reserve(static_cast<size_t>(mesh.getMaxTiles()) + 1);
    for (int t = 0; t < mesh.getMaxTiles(); ++t) {
      offsets_.push_back(polys_.size());
      const dtMeshTile* tile = mesh.getTile(t);
      if (tile == nullptr || tile->header == nullptr) continue;
      for (int i = 0; i < tile->header->polyCount; ++i) polys_.emplace_back(tile, i);
    }
    offsets_.push_back(polys_.size());
  }

  size_t polygon_count() const { return polys_.size(); }
  const std::vector<size_t>& offsets() const { return offsets_; }
  const dtMeshTile& tile(size_t p) const { return *polys_[p].first; }
  const dtPoly& poly(size_t p) const { return polys_[p].first->polys[polys_[p].second]; }
  dtPolyRef ref(size_t p) const {
    return mesh_.getPolyRefBase(polys_[p].first) | static_cast<dtPolyRef>(polys_[p].second);
  }
  // a ground polygon with the walk flag (what the queries' filter lets through)
  bool walkable(size_t p) const {
    const dtPoly& q = poly(p);
    return q.getType() == DT_POLYTYPE_GROUND && (q.flags & kPolyFlagWalk) != 0;
  }

  // The polygon of a reference; nullopt for one of no tile of this index.
  static std::optional<size_t> global_index(const dtNavMesh& mesh, const std::vector<size_t>& offsets,
                                            dtPolyRef ref) {
    const unsigned int t = mesh.decodePolyIdTile(ref);
    const unsigned int i = mesh.decodePolyIdPoly(ref);
    if (t + 1 >= offsets.size() || offsets[t] + i >= offsets[t + 1]) return std::nullopt;
    return offsets[t] + i;
  }

  template <typename Visit>
  void for_each_neighbour(size_t p, Visit&& visit) const {
    const dtMeshTile& t = tile(p);
    for (unsigned int k = poly(p).firstLink; k != DT_NULL_LINK; k = t.links[k].next) {
      const std::optional<size_t> q = global_index(mesh_, offsets_, t.links[k].ref);
      if (q) visit(*q);
    }
  }

  template <typename Visit>
  void for_each_vertex(size_t p, Visit&& visit) const {
    const dtMeshTile& t = tile(p);
    const dtPoly& q = poly(p);
    for (int j = 0; j < q.vertCount; ++j) visit(to_vec(&t.verts[3 * q.verts[j]]));
  }

  // visit(a, b, c) for each triangle of the polygon's detail mesh
  template <typename Visit>
  void for_each_detail_triangle(size_t p, Visit&& visit) const {
    const dtMeshTile& t = tile(p);
    const dtPoly& q = poly(p);
    const dtPolyDetail& d = t.detailMeshes[polys_[p].second];
    const auto corner = [&](unsigned char k) {
      return k < q.vertCount ? to_vec(&t.verts[3 * q.verts[k]])
                             : to_vec(&t.detailVerts[3 * (d.vertBase + k - q.vertCount)]);
    };
    for (int j = 0; j < d.triCount; ++j) {
      const unsigned char* tri = &t.detailTris[4 * (d.triBase + j)];
      visit(corner(tri[0]), corner(tri[1]), corner(tri[2]));
    }
  }

  // area of the polygon's detail triangles (in square metres)
  double area_m2(size_t p) const {
    double area = 0.0;
    for_each_detail_triangle(p, [&](const Vec3f& a, const Vec3f& b, const Vec3f& c) {
      area += 0.5 * static_cast<double>((b - a).cross(c - a).norm());
    });
    return area;
  }

 private:
  const dtNavMesh& mesh_;
  std::vector<std::pair<const dtMeshTile*, int>> polys_;
  std::vector<size_t> offsets_;  // first polygon of each tile slot, then the count
};

}  // namespace stegnav::sim::navmesh_detail
