// Sampling the navmesh on a lattice: each walkable polygon's detail
// triangles scan-converted in x-z, the height interpolated in the triangle.
#include "stegnav/sim/navmesh_raster.hpp"

#include <DetourNavMesh.h>

#include <algorithm>
#include <cmath>

#include "navmesh_polygons.hpp"

namespace stegnav::sim {

using namespace navmesh_detail;

namespace {

// two samples of one lattice point closer than this in height are one
// surface met twice (on the shared edge of two polygons)
constexpr float kSameSurface_m = 0.05f;
constexpr double kFloorWindow_m = 0.25;  // a storey's samples lie this close to its height
constexpr double kFloorSeparation_m = 1.0;  // storeys closer than this are one (a bed's top is not a storey)
const float kLevelCosine = static_cast<float>(std::cos(15.0 * kPi / 180.0));  // a level surface's normal

struct Placed {
  size_t cell;
  NavSample sample;
};

// 2D edge function: > 0 when p is left of a -> b (x-z)
double edge(const Vec3f& a, const Vec3f& b, double px, double pz) {
  return (static_cast<double>(b.x()) - a.x()) * (pz - a.z()) - (static_cast<double>(b.z()) - a.z()) * (px - a.x());
}

void scan_triangle(const NavLattice& lattice, const Vec3f& a, const Vec3f& b, const Vec3f& c, int island,
                   std::vector<Placed>* out) {
  const double area = edge(a, b, c.x(), c.z());
  if (std::abs(area) < 1e-12) return;  // vertical or degenerate: no surface seen from above
  const double s = lattice.spacing_m;
  const auto first = [&](float lo, float origin) { return static_cast<int>(std::ceil((lo - origin) / s - 0.5)); };
  const auto last = [&](float hi, float origin) { return static_cast<int>(std::floor((hi - origin) / s - 0.5)); };
  const int i0 = std::max(0, first(std::min({a.x(), b.x(), c.x()}), lattice.origin_xz_m.x()));
  const int i1 = std::min(lattice.size_x - 1, last(std::max({a.x(), b.x(), c.x()}), lattice.origin_xz_m.x()));
  const int j0 = std::max(0, first(std::min({a.z(), b.z(), c.z()}), lattice.origin_xz_m.y()));
  const int j1 = std::min(lattice.size_z - 1, last(std::max({a.z(), b.z(), c.z()}), lattice.origin_xz_m.y()));
  const double tolerance = 1e-9 * std::abs(area);
  const Vec3f normal = (b - a).cross(c - a);
  const bool level = std::abs(normal.y()) >= kLevelCosine * normal.norm();
  for (int j = j0; j <= j1; ++j) {
    for (int i = i0; i <= i1; ++i) {
      const Vec2f p = lattice.point_xz_m(i, j);
      // barycentric weights; points on an edge count (duplicates merge later)
      const double wa = edge(b, c, p.x(), p.y()) / area;
      const double wb = edge(c, a, p.x(), p.y()) / area;
      const double wc = edge(a, b, p.x(), p.y()) / area;
      if (wa < -tolerance || wb < -tolerance || wc < -tolerance) continue;
      const double y = wa * a.y() + wb * b.y() + wc * c.y();
      const size_t cell = static_cast<size_t>(j) * static_cast<size_t>(lattice.size_x) + static_cast<size_t>(i);
      out->push_back({cell, {static_cast<float>(y), island, level}});
    }
  }
}

}  // namespace

bool NavLattice::cell_of(const Vec3f& p_m, int* i, int* j) const {
  const int x = static_cast<int>(std::floor((p_m.x() - origin_xz_m.x()) / spacing_m));
  const int z = static_cast<int>(std::floor((p_m.z() - origin_xz_m.y()) / spacing_m));
  if (x < 0 || z < 0 || x >= size_x || z >= size_z) return false;
  *i = x;
  *j = z;
  return true;
}

NavLattice NavLattice::covering(const Box3f& bounds_m, double spacing_m) {
  NavLattice lattice;
  lattice.spacing_m = spacing_m;
  if (bounds_m.empty()) return lattice;
  const double x0 = std::floor(bounds_m.min_m.x() / spacing_m), z0 = std::floor(bounds_m.min_m.z() / spacing_m);
  const double x1 = std::ceil(bounds_m.max_m.x() / spacing_m), z1 = std::ceil(bounds_m.max_m.z() / spacing_m);
  lattice.origin_xz_m = Vec2f(static_cast<float>(x0 * spacing_m), static_cast<float>(z0 * spacing_m));
  lattice.size_x = std::max(1, static_cast<int>(x1 - x0));
  lattice.size_z = std::max(1, static_cast<int>(z1 - z0));
  return lattice;
}

NavMeshRaster::NavMeshRaster(const NavMesh& navmesh, const NavLattice& lattice) : lattice_(lattice) {
  const size_t cells = static_cast<size_t>(std::max(0, lattice.size_x)) * static_cast<size_t>(std::max(0, lattice.size_z));
  std::vector<Placed> placed;
  const PolygonIndex index(navmesh.detour());
  for (size_t p = 0; p < index.polygon_count() && cells > 0; ++p) {
    if (!index.walkable(p)) continue;
    const int island = navmesh.island_of_ref(index.ref(p));
    if (island < 0) continue;
    index.for_each_detail_triangle(
        p, [&](const Vec3f& a, const Vec3f& b, const Vec3f& c) { scan_triangle(lattice_, a, b, c, island, &placed); });
  }
  std::sort(placed.begin(), placed.end(), [](const Placed& x, const Placed& y) {
    return x.cell != y.cell ? x.cell < y.cell : x.sample.y_m < y.sample.y_m;
  });
  first_.assign(cells + 1, 0);
  samples_.reserve(placed.size());
  size_t k = 0;
  for (size_t c = 0; c < cells; ++c) {
    first_[c] = samples_.size();
    for (; k < placed.size() && placed[k].cell == c; ++k) {
      const bool repeat = samples_.size() > first_[c] && placed[k].sample.y_m - samples_.back().y_m < kSameSurface_m;
      if (!repeat) samples_.push_back(placed[k].sample);
    }
  }
  first_[cells] = samples_.size();
}

std::vector<NavFloor> NavMeshRaster::floors(double min_area_m2) const {
  std::vector<float> heights;
  heights.reserve(samples_.size());
  for (const NavSample& s : samples_) {
    if (s.level) heights.push_back(s.y_m);
  }
  std::sort(heights.begin(), heights.end());
  // the area within the window of each sample's height, by two pointers
  struct Peak {
    double y_m, area_m2;
  };
  std::vector<Peak> peaks;
  size_t lo = 0, hi = 0;
  for (size_t k = 0; k < heights.size(); ++k) {
    while (heights[lo] < heights[k] - kFloorWindow_m) ++lo;
    while (hi < heights.size() && heights[hi] <= heights[k] + kFloorWindow_m) ++hi;
    const double area = static_cast<double>(hi - lo) * cell_area_m2();
    if (area >= min_area_m2) peaks.push_back({heights[k], area});
  }
  // the largest first, each taking its neighbourhood
  std::stable_sort(peaks.begin(), peaks.end(), [](const Peak& a, const Peak& b) { return a.area_m2 > b.area_m2; });
  std::vector<NavFloor> floors;
  for (const Peak& peak : peaks) {
    const bool taken = std::any_of(floors.begin(), floors.end(), [&](const NavFloor& f) {
      return std::abs(f.y_m - peak.y_m) < kFloorSeparation_m;
    });
    if (taken) continue;
    const auto begin = std::lower_bound(heights.begin(), heights.end(), static_cast<float>(peak.y_m - kFloorWindow_m));
    const auto end = std::upper_bound(heights.begin(), heights.end(), static_cast<float>(peak.y_m + kFloorWindow_m));
    floors.push_back({static_cast<double>(*(begin + (end - begin) / 2)), peak.area_m2});
  }
  std::sort(floors.begin(), floors.end(), [](const NavFloor& a, const NavFloor& b) { return a.y_m < b.y_m; });
  return floors;
}

const NavFloor* largest_floor(const std::vector<NavFloor>& floors) {
  const auto it = std::max_element(floors.begin(), floors.end(),
                                   [](const NavFloor& a, const NavFloor& b) { return a.area_m2 < b.area_m2; });
  return it == floors.end() ? nullptr : &*it;
}

}  // namespace stegnav::sim
