// Queries on the navmesh as habitat-sim's PathFinder makes them: snapping
// (findNearestPoly), geodesics (findPath + findStraightPath, 3D length),
// islands, random points and the body's step (moveAlongSurface).
#include <DetourCommon.h>
#include <DetourNavMesh.h>
#include <DetourNavMeshQuery.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "navmesh_detour.hpp"
#include "navmesh_polygons.hpp"
#include "stegnav/core/error.hpp"
#include "stegnav/sim/navmesh.hpp"

namespace stegnav::sim {

using namespace navmesh_detail;

struct NavMeshQuery::Snap {
  dtPolyRef ref = 0;
  Vec3f point_m = Vec3f::Zero();
  int island = -1;
};

namespace {

dtQueryFilter walk_filter() {
  dtQueryFilter filter;
  filter.setIncludeFlags(kPolyFlagWalk);
  filter.setExcludeFlags(0);
  return filter;
}

// the point where segment a-b (x-z) crosses segment c-d, as a fraction of a-b
std::optional<float> crossing(const Vec3f& a, const Vec3f& b, const float* c, const float* d) {
  const float rx = b.x() - a.x(), rz = b.z() - a.z();
  const float sx = d[0] - c[0], sz = d[2] - c[2];
  const float denom = rx * sz - rz * sx;
  if (std::abs(denom) < 1e-12f) return std::nullopt;
  const float qx = c[0] - a.x(), qz = c[2] - a.z();
  const float t = (qx * sz - qz * sx) / denom;
  const float u = (qx * rz - qz * rx) / denom;
  if (t < 0.0f || t > 1.0f || u < 0.0f || u > 1.0f) return std::nullopt;
  return t;
}

// Whether direction `dir` (x-z) points out of the polygon through its edge
// c-d: along the edge's normal away from the polygon's centroid.
bool heads_out(const dtPoly& poly, const dtMeshTile& tile, const float* c, const float* d, const Vec3f& dir) {
  float cx = 0.0f, cz = 0.0f;
  for (int k = 0; k < poly.vertCount; ++k) {
    cx += tile.verts[3 * poly.verts[k]];
    cz += tile.verts[3 * poly.verts[k] + 2];
  }
  cx /= static_cast<float>(poly.vertCount);
  cz /= static_cast<float>(poly.vertCount);
  float nx = d[2] - c[2], nz = -(d[0] - c[0]);
  if (nx * (cx - c[0]) + nz * (cz - c[2]) > 0.0f) nx = -nx, nz = -nz;  // away from the centroid
  return nx * dir.x() + nz * dir.z() > 0.0f;
}

}  // namespace

NavMeshQuery::NavMeshQuery(std::shared_ptr<const NavMesh> navmesh)
    : navmesh_(std::move(navmesh)), polygons_(std::make_unique<PolygonIndex>(*navmesh_->mesh_)) {
  query_ = dtAllocNavMeshQuery();
  if (query_ == nullptr || dtStatusFailed(query_->init(navmesh_->mesh_, kMaxQueryNodes))) {
    dtFreeNavMeshQuery(query_);
    throw Error("navmesh: Detour could not make a query (out of memory)");
  }
}

NavMeshQuery::~NavMeshQuery() { dtFreeNavMeshQuery(query_); }

bool NavMeshQuery::snap(const Vec3f& p_m, int island, Snap* out) {
  const dtQueryFilter filter = walk_filter();
  float nearest[3];
  dtPolyRef ref = 0;
  if (island < 0) {
    if (dtStatusFailed(query_->findNearestPoly(p_m.data(), kSnapHalfExtents_m, &filter, &ref, nearest)) || ref == 0) {
      return false;
    }
  } else {
    // the nearest polygon of that island: the candidates in the box, closest point first
    constexpr int kCandidates = 512;
    dtPolyRef candidates[kCandidates];
    int count = 0;
    query_->queryPolygons(p_m.data(), kSnapHalfExtents_m, &filter, candidates, &count, kCandidates);
    float best = std::numeric_limits<float>::infinity();
    for (int i = 0; i < count; ++i) {
      if (navmesh_->island_of_ref(candidates[i]) != island) continue;
      float closest[3];
      bool over = false;
      if (dtStatusFailed(query_->closestPointOnPoly(candidates[i], p_m.data(), closest, &over))) continue;
      const float d = dtVdistSqr(closest, p_m.data());
      if (d < best) {
        best = d;
        ref = candidates[i];
        dtVcopy(nearest, closest);
      }
    }
    if (ref == 0) return false;
  }
  out->ref = ref;
  out->point_m = to_vec(nearest);
  out->island = navmesh_->island_of_ref(ref);
  return std::isfinite(nearest[0]) && std::isfinite(nearest[1]) && std::isfinite(nearest[2]);
}

std::optional<Vec3f> NavMeshQuery::snap_point(const Vec3f& p_m, int island) {
  Snap s;
  if (!snap(p_m, island, &s)) return std::nullopt;
  return s.point_m;
}

int NavMeshQuery::island_of(const Vec3f& p_m) {
  Snap s;
  return snap(p_m, -1, &s) ? s.island : -1;
}

bool NavMeshQuery::is_navigable(const Vec3f& p_m, double max_y_delta_m) {
  Snap s;
  if (!snap(p_m, -1, &s)) return false;
  if (std::abs(s.point_m.y() - p_m.y()) > max_y_delta_m) return false;
  const Vec2f d(s.point_m.x() - p_m.x(), s.point_m.z() - p_m.z());
  return d.norm() <= 1e-2f;
}

std::optional<double> NavMeshQuery::path_between(const Snap& from, const Vec3f& from_m, const Snap& to,
                                                 const Vec3f& to_m, std::vector<Vec3f>* points) {
  if (from.island != to.island || from.island < 0) return std::nullopt;
  if (from.ref == to.ref && from.point_m.isApprox(to.point_m)) {
    if (points != nullptr) *points = {from.point_m, to.point_m};
    return 0.0;
  }
  const dtQueryFilter filter = walk_filter();
  dtPolyRef polys[kMaxPathPolys];
  int poly_count = 0;
  // any status but plain success (a partial path, out of nodes, a full
  // buffer) is no path, as in habitat-sim
  if (query_->findPath(from.ref, to.ref, from.point_m.data(), to.point_m.data(), &filter, polys, &poly_count,
                       kMaxPathPolys) != DT_SUCCESS ||
      poly_count == 0) {
    return std::nullopt;
  }
  float straight[3 * kMaxPathPolys];
  int straight_count = 0;
  // the requested (unsnapped) ends, as habitat-sim passes them
  if (query_->findStraightPath(from_m.data(), to_m.data(), polys, poly_count, straight, nullptr, nullptr,
                               &straight_count, kMaxPathPolys) != DT_SUCCESS ||
      straight_count == 0) {
    return std::nullopt;
  }
  std::vector<Vec3f> path;
  path.reserve(static_cast<size_t>(straight_count));
  for (int i = 0; i < straight_count; ++i) path.push_back(to_vec(&straight[3 * i]));
  const double length = polyline_length_m(path);
  if (points != nullptr) *points = std::move(path);
  return length;
}

std::optional<double> NavMeshQuery::distance(const Vec3f& from_m, const Vec3f& to_m) {
  Snap from, to;
  if (!snap(from_m, -1, &from) || !snap(to_m, -1, &to)) return std::nullopt;
  return path_between(from, from_m, to, to_m, nullptr);
}

std::optional<double> NavMeshQuery::distance_to_nearest(const Vec3f& from_m, const std::vector<Vec3f>& ends,
                                                        size_t* nearest_index) {
  return distance_to_nearest(from_m, snap_ends(ends), nearest_index);
}

NavEnds NavMeshQuery::snap_ends(const std::vector<Vec3f>& ends) {
  NavEnds out;
  out.points_m = ends;
  for (const Vec3f& end : ends) {
    Snap s;
    const bool ok = snap(end, -1, &s);
    out.refs.push_back(ok ? s.ref : 0);
    out.snapped_m.push_back(ok ? s.point_m : end);
    out.islands.push_back(ok ? s.island : -1);
  }
  return out;
}

std::optional<double> NavMeshQuery::distance_to_nearest(const Vec3f& from_m, const NavEnds& ends, size_t* nearest_index) {
  Snap from;
  if (!snap(from_m, -1, &from)) return std::nullopt;
  // the ends on the start's island, nearest first (straight-line distance, a lower bound)
  std::vector<std::pair<double, size_t>> order;
  for (size_t i = 0; i < ends.points_m.size(); ++i) {
    if (ends.refs[i] == 0 || ends.islands[i] != from.island) continue;
    order.emplace_back((ends.points_m[i] - from_m).norm(), i);
  }
  std::sort(order.begin(), order.end());
  std::optional<double> best;
  for (const auto& [bound, i] : order) {
    if (best && bound >= *best) break;
    Snap to;
    to.ref = ends.refs[i];
    to.point_m = ends.snapped_m[i];
    to.island = ends.islands[i];
    const std::optional<double> d = path_between(from, from_m, to, ends.points_m[i], nullptr);
    if (d && (!best || *d < *best)) {
      best = d;
      if (nearest_index != nullptr) *nearest_index = i;
    }
  }
  return best;
}

std::vector<Vec3f> NavMeshQuery::shortest_path(const Vec3f& from_m, const Vec3f& to_m) {
  Snap from, to;
  std::vector<Vec3f> points;
  if (!snap(from_m, -1, &from) || !snap(to_m, -1, &to)) return points;
  if (!path_between(from, from_m, to, to_m, &points)) points.clear();
  return points;
}

std::optional<Vec3f> NavMeshQuery::random_point(std::mt19937_64* random, int island, int max_tries) {
  const NavMesh& mesh = *navmesh_;
  const std::vector<std::pair<size_t, double>>& cdf =
      island < 0 ? mesh.area_cdf_ : mesh.island_area_cdf_.at(static_cast<size_t>(island));
  if (cdf.empty() || cdf.back().second <= 0.0) return std::nullopt;
  const PolygonIndex& index = *polygons_;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int attempt = 0; attempt < std::max(1, max_tries); ++attempt) {
    // a polygon by area, a detail triangle of it by area, a point of it uniformly
    const double pick = unit(*random) * cdf.back().second;
    const auto it = std::lower_bound(cdf.begin(), cdf.end(), pick,
                                     [](const std::pair<size_t, double>& e, double v) { return e.second < v; });
    const size_t poly = (it == cdf.end() ? cdf.back() : *it).first;
    if (!index.walkable(poly)) continue;
    std::vector<std::array<Vec3f, 3>> triangles;
    std::vector<double> areas;
    index.for_each_detail_triangle(poly, [&](const Vec3f& a, const Vec3f& b, const Vec3f& c) {
      triangles.push_back({a, b, c});
      areas.push_back(0.5 * static_cast<double>((b - a).cross(c - a).norm()) + (areas.empty() ? 0.0 : areas.back()));
    });
    if (triangles.empty() || areas.back() <= 0.0) continue;
    const double t_pick = unit(*random) * areas.back();
    const size_t t = static_cast<size_t>(std::lower_bound(areas.begin(), areas.end(), t_pick) - areas.begin());
    const std::array<Vec3f, 3>& tri = triangles[std::min(t, triangles.size() - 1)];
    double u = unit(*random), v = unit(*random);
    if (u + v > 1.0) {
      u = 1.0 - u;
      v = 1.0 - v;
    }
    const Vec3f p = tri[0] + static_cast<float>(u) * (tri[1] - tri[0]) + static_cast<float>(v) * (tri[2] - tri[0]);
    if (p.allFinite()) return p;
  }
  return std::nullopt;
}

NavStep NavMeshQuery::try_step(const Vec3f& start_m, const Vec3f& end_m, bool allow_sliding) {
  // Habitat's rule: collided when the step moved less than asked (squared lengths)
  const auto ended_at = [&](const Vec3f& position_m) {
    return NavStep{position_m, (position_m - start_m).squaredNorm() + 1e-5f < (end_m - start_m).squaredNorm()};
  };
  Snap from, to;
  // either end off the navmesh, or the ends on different islands: no move
  if (!snap(start_m, -1, &from) || !snap(end_m, -1, &to) || from.island != to.island) return ended_at(start_m);
  const dtQueryFilter filter = walk_filter();
  dtPolyRef visited[kMaxPathPolys];
  int visited_count = 0;
  float result[3];
  if (dtStatusFailed(query_->moveAlongSurface(from.ref, from.point_m.data(), end_m.data(), &filter, result, visited,
                                              &visited_count, kMaxPathPolys)) ||
      visited_count == 0) {
    return ended_at(start_m);
  }
  dtPolyRef result_ref = visited[visited_count - 1];
  if (!allow_sliding) {
    // stop at the first wall the segment start -> end crosses: the walls
    // (edges without a walkable neighbour) of the polygons the move visited
    float first = 2.0f;
    const Vec3f a = from.point_m;
    for (int v = 0; v < visited_count; ++v) {
      const dtMeshTile* tile = nullptr;
      const dtPoly* poly = nullptr;
      if (dtStatusFailed(navmesh_->mesh_->getTileAndPolyByRef(visited[v], &tile, &poly))) continue;
      for (int j = 0; j < poly->vertCount; ++j) {
        bool portal = false;
        for (unsigned int k = poly->firstLink; k != DT_NULL_LINK; k = tile->links[k].next) {
          if (tile->links[k].edge != j) continue;
          const dtMeshTile* other_tile = nullptr;
          const dtPoly* other = nullptr;
          navmesh_->mesh_->getTileAndPolyByRefUnsafe(tile->links[k].ref, &other_tile, &other);
          // the walk filter's test (Debian's Detour does not export passFilter)
          if (other != nullptr && (other->flags & kPolyFlagWalk) != 0) portal = true;
        }
        if (portal) continue;
        const float* c = &tile->verts[3 * poly->verts[j]];
        const float* d = &tile->verts[3 * poly->verts[(j + 1) % poly->vertCount]];
        // only a wall the step leaves its polygon through: one it heads out
        // of, not one at its back (a start on a wall's edge walks away from it)
        if (!heads_out(*poly, *tile, c, d, end_m - a)) continue;
        const std::optional<float> t = crossing(a, end_m, c, d);
        if (t && *t < first) first = *t;
      }
    }
    if (first <= 1.0f) {
      // just short of the wall, on the polygon there
      const float back = std::max(0.0f, first - 1e-3f / std::max(1e-6f, (end_m - a).norm()));
      const Vec3f stop = a + back * (end_m - a);
      const float near_extents[3] = {0.05f, 1.0f, 0.05f};
      dtPolyRef ref = 0;
      float nearest[3];
      if (dtStatusSucceed(query_->findNearestPoly(stop.data(), near_extents, &filter, &ref, nearest)) && ref != 0) {
        dtVcopy(result, nearest);
        result_ref = ref;
      } else {
        dtVcopy(result, a.data());
        result_ref = from.ref;
      }
    }
  }
  float height = result[1];
  if (dtStatusSucceed(query_->getPolyHeight(result_ref, result, &height))) result[1] = height;
  return ended_at(to_vec(result));
}

}  // namespace stegnav::sim
