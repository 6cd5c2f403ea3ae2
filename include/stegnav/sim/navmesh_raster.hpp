#pragma once
// The navmesh seen from above, sampled at the points of a square lattice: at
// each point every surface of the navmesh over it (a storey, a landing, a
// bed's top), with its height and island, lowest first. It serves pictures
// (stegnav navgrid, the report's floor maps) and regular sampling of the
// floor (view-point candidates, the house checks' rooms); where the agent can
// go and how far it is stay the NavMeshQuery's.
//
// A sample is a point of a walkable polygon's detail triangles (the surface
// Detour's queries snap to), so every sample snaps to itself.
#include <utility>
#include <vector>

#include "stegnav/core/geometry.hpp"
#include "stegnav/sim/navmesh.hpp"

namespace stegnav::sim {

// Lattice point (i, j) lies at the centre of the square cell whose corner is
// origin + (i, j) * spacing, for 0 <= i < size_x, 0 <= j < size_z.
struct NavLattice {
  Vec2f origin_xz_m = Vec2f::Zero();  // corner (min x, min z) of cell (0, 0)
  double spacing_m = 0.05;
  int size_x = 0, size_z = 0;

  Vec2f point_xz_m(int i, int j) const {
    return origin_xz_m + Vec2f(static_cast<float>((i + 0.5) * spacing_m), static_cast<float>((j + 0.5) * spacing_m));
  }
  // The cell containing (x, z); false when outside the lattice.
  bool cell_of(const Vec3f& p_m, int* i, int* j) const;
  // Cells of `spacing_m` covering `bounds` in x-z, their corners on multiples
  // of the spacing (lattices of one spacing share their points).
  static NavLattice covering(const Box3f& bounds_m, double spacing_m);
};

struct NavSample {
  float y_m = 0.0f;    // the surface's height at the lattice point
  int island = -1;     // NavMesh::islands() index
  bool level = false;  // the surface there is within 15 degrees of level (no stair flight, no roof slope)
};

// One storey of a raster: a height with much navigable area around it.
struct NavFloor {
  double y_m = 0.0;     // median height of its samples
  double area_m2 = 0.0;  // samples times the cell area
};

class NavMeshRaster {
 public:
  NavMeshRaster(const NavMesh& navmesh, const NavLattice& lattice);

  const NavLattice& lattice() const { return lattice_; }
  // The samples over lattice point (i, j), lowest first ([first, second)).
  std::pair<const NavSample*, const NavSample*> samples(int i, int j) const {
    const size_t c = static_cast<size_t>(j) * static_cast<size_t>(lattice_.size_x) + static_cast<size_t>(i);
    return {samples_.data() + first_[c], samples_.data() + first_[c + 1]};
  }
  Vec3f position_m(int i, int j, const NavSample& s) const {
    const Vec2f p = lattice_.point_xz_m(i, j);
    return Vec3f(p.x(), s.y_m, p.y());
  }
  size_t sample_count() const { return samples_.size(); }
  double cell_area_m2() const { return lattice_.spacing_m * lattice_.spacing_m; }

  // calls visit(i, j, sample) for every sample, lattice row by row
  template <typename Visit>
  void for_each(Visit&& visit) const {
    for (int j = 0; j < lattice_.size_z; ++j) {
      for (int i = 0; i < lattice_.size_x; ++i) {
        const auto [first, last] = samples(i, j);
        for (const NavSample* s = first; s != last; ++s) visit(i, j, *s);
      }
    }
  }

  // The storeys: heights where at least min_area_m2 of level navigable
  // surface lies within 0.25 m, 1 m apart at least (a bed's top is not a
  // storey; flights of stairs and sloping roofs are not level), lowest
  // first. A flat scene has one.
  std::vector<NavFloor> floors(double min_area_m2 = 2.0) const;

 private:
  NavLattice lattice_;
  std::vector<size_t> first_;  // by cell j * size_x + i, then the count
  std::vector<NavSample> samples_;
};

// The floor of `floors` with the largest area; nullptr when there is none.
const NavFloor* largest_floor(const std::vector<NavFloor>& floors);

}  // namespace stegnav::sim
