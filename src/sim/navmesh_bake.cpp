// Baking: Recast over the scene's triangles in the steps and with the unit
// conversions of habitat-sim's PathFinder::Impl::build (watershed regions,
// one tile, BV tree), then Detour's navmesh data.
#include <DetourNavMesh.h>
#include <DetourNavMeshBuilder.h>
#include <Recast.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>
#include <vector>

#include "navmesh_detour.hpp"
#include "stegnav/core/error.hpp"
#include "stegnav/core/log.hpp"
#include "stegnav/sim/navmesh.hpp"

namespace stegnav::sim {
namespace {

using namespace navmesh_detail;

template <typename T, void (*Free)(T*)>
struct RecastDeleter {
  void operator()(T* p) const { Free(p); }
};
using Heightfield = std::unique_ptr<rcHeightfield, RecastDeleter<rcHeightfield, rcFreeHeightField>>;
using CompactHeightfield =
    std::unique_ptr<rcCompactHeightfield, RecastDeleter<rcCompactHeightfield, rcFreeCompactHeightfield>>;
using ContourSet = std::unique_ptr<rcContourSet, RecastDeleter<rcContourSet, rcFreeContourSet>>;
using PolyMesh = std::unique_ptr<rcPolyMesh, RecastDeleter<rcPolyMesh, rcFreePolyMesh>>;
using PolyMeshDetail = std::unique_ptr<rcPolyMeshDetail, RecastDeleter<rcPolyMeshDetail, rcFreePolyMeshDetail>>;

void require_step(bool ok, const std::string& what, const char* step) {
  if (!ok) throw Error(cat(what, ": navmesh: Recast's ", step, " failed"));
}

// rcConfig from the settings, as PathFinder converts them: heights rounded
// up, the climb rounded down, lengths truncated to cells.
rcConfig recast_config(const NavMeshSettings& s, const Box3f& bounds) {
  rcConfig cfg{};
  cfg.cs = static_cast<float>(s.cell_size_m);
  cfg.ch = static_cast<float>(s.cell_height_m);
  cfg.walkableSlopeAngle = static_cast<float>(s.agent_max_slope_deg);
  cfg.walkableHeight = static_cast<int>(std::ceil(static_cast<float>(s.agent_height_m) / cfg.ch));
  cfg.walkableClimb = static_cast<int>(std::floor(static_cast<float>(s.agent_max_climb_m) / cfg.ch));
  cfg.walkableRadius = static_cast<int>(std::ceil(static_cast<float>(s.agent_radius_m) / cfg.cs));
  cfg.maxEdgeLen = static_cast<int>(static_cast<float>(s.edge_max_len_m) / cfg.cs);
  cfg.maxSimplificationError = static_cast<float>(s.edge_max_error);
  cfg.minRegionArea = static_cast<int>(rcSqr(static_cast<float>(s.region_min_size)));
  cfg.mergeRegionArea = static_cast<int>(rcSqr(static_cast<float>(s.region_merge_size)));
  cfg.maxVertsPerPoly = static_cast<int>(s.verts_per_poly);
  cfg.detailSampleDist = s.detail_sample_dist < 0.9 ? 0.0f : cfg.cs * static_cast<float>(s.detail_sample_dist);
  cfg.detailSampleMaxError = cfg.ch * static_cast<float>(s.detail_sample_max_error);
  for (int k = 0; k < 3; ++k) {
    cfg.bmin[k] = bounds.min_m[k];
    cfg.bmax[k] = bounds.max_m[k];
  }
  rcCalcGridSize(cfg.bmin, cfg.bmax, cfg.cs, &cfg.width, &cfg.height);
  return cfg;
}

// A floor modelled from below (its triangles facing down) is not walkable.
// The level area facing down and facing up within 0.5 m of the scene's
// lowest point, where a floor would be (ceilings are higher up), in m².
std::pair<double, double> bottom_level_areas_m2(const TriangleMesh& mesh, const Box3f& bounds, double max_slope_deg) {
  const float level = static_cast<float>(std::cos(deg_to_rad(max_slope_deg)));
  double down = 0.0, up = 0.0;
  for (size_t t = 0; t < mesh.triangle_count(); ++t) {
    const Vec3f& a = mesh.positions_m[mesh.indices[3 * t]];
    const Vec3f& b = mesh.positions_m[mesh.indices[3 * t + 1]];
    const Vec3f& c = mesh.positions_m[mesh.indices[3 * t + 2]];
    if ((a.y() + b.y() + c.y()) / 3.0f > bounds.min_m.y() + 0.5f) continue;
    const Vec3f n = (b - a).cross(c - a);
    const float length = n.norm();
    if (length <= 0.0f) continue;
    if (n.y() / length <= -level) down += 0.5 * length;
    if (n.y() / length >= level) up += 0.5 * length;
  }
  return {down, up};
}

}  // namespace

std::shared_ptr<const NavMesh> NavMesh::bake(const TriangleMesh& mesh, const NavMeshSettings& settings,
                                             const std::string& what) {
  settings.validate();
  if (mesh.triangle_count() == 0) throw Error(cat(what, ": navmesh: the scene has no triangles"));
  const Box3f bounds = mesh.bounds();
  const rcConfig cfg = recast_config(settings, bounds);
  rcContext context(false);

  std::vector<float> verts(3 * mesh.vertex_count());
  for (size_t v = 0; v < mesh.vertex_count(); ++v) {
    for (int k = 0; k < 3; ++k) verts[3 * v + k] = mesh.positions_m[v][k];
  }
  const std::vector<int> tris(mesh.indices.begin(), mesh.indices.end());
  const int nverts = static_cast<int>(mesh.vertex_count());
  const int ntris = static_cast<int>(mesh.triangle_count());

  const auto [down_m2, up_m2] = bottom_level_areas_m2(mesh, bounds, settings.agent_max_slope_deg);
  // (a floor slab faces both ways; a floor with nothing facing up beside
  // what faces down was modelled from below)
  if (down_m2 > 1.0 && up_m2 < 0.1 * down_m2) {
    log_warn(what, ": ", std::round(down_m2 * 10.0) / 10.0, " m² of level triangles at the bottom of the scene face down ",
             "and are dropped from the navmesh (a floor modelled from below? its winding, or --up z)");
  }
  // 3: walkable triangles by slope (first here, so that a scene without
  // any is told so before a heightfield is made for it)
  std::vector<unsigned char> areas(mesh.triangle_count(), 0);
  rcMarkWalkableTriangles(&context, cfg.walkableSlopeAngle, verts.data(), nverts, tris.data(), ntris, areas.data());
  if (std::none_of(areas.begin(), areas.end(), [](unsigned char a) { return a == RC_WALKABLE_AREA; })) {
    throw Error(cat(what, ": no navigable floor: no up-facing triangle within ", settings.agent_max_slope_deg,
                    " degrees of level"));
  }
  // 1-2: the voxel heightfield
  Heightfield solid(rcAllocHeightfield());
  require_step(solid != nullptr, what, "rcAllocHeightfield");
  require_step(rcCreateHeightfield(&context, *solid, cfg.width, cfg.height, cfg.bmin, cfg.bmax, cfg.cs, cfg.ch), what,
               "rcCreateHeightfield");
  // 4: the triangles rasterised
  require_step(rcRasterizeTriangles(&context, verts.data(), nverts, tris.data(), areas.data(), ntris, *solid,
                                    cfg.walkableClimb),
               what, "rcRasterizeTriangles");
  // 5: the three filters
  if (settings.filter_low_hanging_obstacles) rcFilterLowHangingWalkableObstacles(&context, cfg.walkableClimb, *solid);
  if (settings.filter_ledge_spans) rcFilterLedgeSpans(&context, cfg.walkableHeight, cfg.walkableClimb, *solid);
  if (settings.filter_walkable_low_height_spans) rcFilterWalkableLowHeightSpans(&context, cfg.walkableHeight, *solid);
  // 6-9: compact heightfield, eroded by the agent's radius, watershed regions
  CompactHeightfield chf(rcAllocCompactHeightfield());
  require_step(chf != nullptr, what, "rcAllocCompactHeightfield");
  require_step(rcBuildCompactHeightfield(&context, cfg.walkableHeight, cfg.walkableClimb, *solid, *chf), what,
               "rcBuildCompactHeightfield");
  solid.reset();
  require_step(rcErodeWalkableArea(&context, cfg.walkableRadius, *chf), what, "rcErodeWalkableArea");
  require_step(rcBuildDistanceField(&context, *chf), what, "rcBuildDistanceField");
  require_step(rcBuildRegions(&context, *chf, 0, cfg.minRegionArea, cfg.mergeRegionArea), what, "rcBuildRegions");
  // 10-12: contours, polygons, detail mesh
  ContourSet contours(rcAllocContourSet());
  require_step(contours != nullptr, what, "rcAllocContourSet");
  require_step(rcBuildContours(&context, *chf, cfg.maxSimplificationError, cfg.maxEdgeLen, *contours), what,
               "rcBuildContours");
  PolyMesh polys(rcAllocPolyMesh());
  require_step(polys != nullptr, what, "rcAllocPolyMesh");
  require_step(rcBuildPolyMesh(&context, *contours, cfg.maxVertsPerPoly, *polys), what, "rcBuildPolyMesh");
  PolyMeshDetail detail(rcAllocPolyMeshDetail());
  require_step(detail != nullptr, what, "rcAllocPolyMeshDetail");
  require_step(rcBuildPolyMeshDetail(&context, *polys, *chf, cfg.detailSampleDist, cfg.detailSampleMaxError, *detail),
               what, "rcBuildPolyMeshDetail");
  if (polys->npolys == 0) {
    throw Error(cat(what, ": no navigable floor: no walkable surface wide and tall enough for the agent"));
  }

  // 13: every polygon is walkable ground
  for (int i = 0; i < polys->npolys; ++i) {
    if (polys->areas[i] == RC_WALKABLE_AREA) polys->areas[i] = kPolyAreaGround;
    polys->flags[i] = kPolyFlagWalk;
  }
  // 14-16: Detour's data for one tile, the walkable values in metres
  dtNavMeshCreateParams params{};
  params.verts = polys->verts;
  params.vertCount = polys->nverts;
  params.polys = polys->polys;
  params.polyAreas = polys->areas;
  params.polyFlags = polys->flags;
  params.polyCount = polys->npolys;
  params.nvp = polys->nvp;
  params.detailMeshes = detail->meshes;
  params.detailVerts = detail->verts;
  params.detailVertsCount = detail->nverts;
  params.detailTris = detail->tris;
  params.detailTriCount = detail->ntris;
  params.walkableHeight = static_cast<float>(settings.agent_height_m);
  params.walkableRadius = static_cast<float>(settings.agent_radius_m);
  params.walkableClimb = static_cast<float>(settings.agent_max_climb_m);
  rcVcopy(params.bmin, polys->bmin);
  rcVcopy(params.bmax, polys->bmax);
  params.cs = cfg.cs;
  params.ch = cfg.ch;
  params.buildBvTree = true;
  unsigned char* data = nullptr;
  int data_size = 0;
  require_step(dtCreateNavMeshData(&params, &data, &data_size), what, "dtCreateNavMeshData");

  std::shared_ptr<NavMesh> navmesh(new NavMesh());
  navmesh->settings_ = settings;
  navmesh->mesh_ = dtAllocNavMesh();
  if (navmesh->mesh_ == nullptr) {
    dtFree(data);
    throw Error(cat(what, ": navmesh: out of memory"));
  }
  if (dtStatusFailed(navmesh->mesh_->init(data, data_size, DT_TILE_FREE_DATA))) {
    dtFree(data);
    throw Error(cat(what, ": navmesh: Detour refused the baked tile"));
  }
  navmesh->index_polygons();
  return navmesh;
}

}  // namespace stegnav::sim
