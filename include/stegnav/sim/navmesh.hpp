#pragma once
// The navigation mesh: where the agent can walk, as Habitat computes it.
//
// Baked from the scene's triangles with Recast in the steps and with the
// defaults of habitat-sim's PathFinder (esp/nav/PathFinder.{h,cpp},
// NavMeshSettings; docs/navigation.md cites the lines), or read from a
// habitat-sim `.navmesh` file as it is. Queries are Detour's: a point snaps to
// the nearest polygon within half-extents (2, 4, 2) m, a geodesic distance is
// findPath + findStraightPath and the sum of the straight path's 3D segment
// lengths, an unreachable or off-mesh end gives no distance (Habitat's inf).
// Coordinates are y up, in metres, as in Habitat's world frame.
//
// A NavMesh is immutable once made and may be shared by threads; queries go
// through a NavMeshQuery, one per thread (Detour's query object keeps its
// node pool between calls).
#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "stegnav/core/geometry.hpp"
#include "stegnav/core/mesh.hpp"

class dtNavMesh;
class dtNavMeshQuery;

namespace stegnav::sim {

namespace navmesh_detail {
class PolygonIndex;
}

// habitat-sim's NavMeshSettings, field for field, with its defaults
// (setDefaults()). Lengths in metres; region sizes in cells (squared by
// Recast's build); detail values in cells (scaled by cell size and height).
struct NavMeshSettings {
  double cell_size_m = 0.05;
  double cell_height_m = 0.2;
  double agent_height_m = 1.5;
  double agent_radius_m = 0.1;
  double agent_max_climb_m = 0.2;
  double agent_max_slope_deg = 45.0;
  double region_min_size = 20.0;
  double region_merge_size = 20.0;
  double edge_max_len_m = 12.0;
  double edge_max_error = 1.3;
  double verts_per_poly = 6.0;
  double detail_sample_dist = 6.0;
  double detail_sample_max_error = 1.0;
  bool filter_low_hanging_obstacles = true;
  bool filter_ledge_spans = true;
  bool filter_walkable_low_height_spans = true;

  // Throws stegnav::Error naming the bad field, e.g. "navmesh.cell_size_m = 0: must be in (0, 1]".
  void validate() const;
  bool operator==(const NavMeshSettings& o) const;
  bool operator!=(const NavMeshSettings& o) const { return !(*this == o); }

  // The field list: read, written and compared through it (core/config_fields.hpp).
  template <typename Archive>
  void serialize(Archive* a) {
    a->field("cell_size_m", &cell_size_m);
    a->field("cell_height_m", &cell_height_m);
    a->field("agent_height_m", &agent_height_m);
    a->field("agent_radius_m", &agent_radius_m);
    a->field("agent_max_climb_m", &agent_max_climb_m);
    a->field("agent_max_slope_deg", &agent_max_slope_deg);
    a->field("region_min_size", &region_min_size);
    a->field("region_merge_size", &region_merge_size);
    a->field("edge_max_len_m", &edge_max_len_m);
    a->field("edge_max_error", &edge_max_error);
    a->field("verts_per_poly", &verts_per_poly);
    a->field("detail_sample_dist", &detail_sample_dist);
    a->field("detail_sample_max_error", &detail_sample_max_error);
    a->field("filter_low_hanging_obstacles", &filter_low_hanging_obstacles);
    a->field("filter_ledge_spans", &filter_ledge_spans);
    a->field("filter_walkable_low_height_spans", &filter_walkable_low_height_spans);
  }
};

// GOAT-Bench's navmesh: habitat-sim's defaults with its agent (radius 0.17,
// height 1.41; config/tasks/goat_stretch_hm3d.yaml) and the climb and cell
// height every GOAT-Bench experiment rebakes with (0.1 m, 0.05 m;
// config/experiments/ver_goat_monolithic.yaml). docs/navigation.md cites them.
NavMeshSettings goat_navmesh_settings();

// One connected part of the navmesh (polygons joined by Detour links).
struct NavIsland {
  double area_m2 = 0.0;  // sum of its polygons' detail-triangle areas
  Box3f bounds_m;        // of its polygons' vertices
};

class NavMesh {
 public:
  // Bakes the navmesh of `mesh` (y up). Throws stegnav::Error starting with
  // `what` when a Recast step fails or nothing is walkable.
  static std::shared_ptr<const NavMesh> bake(const TriangleMesh& mesh, const NavMeshSettings& settings,
                                             const std::string& what);
  // Reads a habitat-sim .navmesh file (src/sim/navmesh_file.cpp for the
  // format); errors name the file and what is wrong.
  static std::shared_ptr<const NavMesh> load(const std::string& path);
  // The same from the file's bytes; errors start with `what`.
  static std::shared_ptr<const NavMesh> from_bytes(const std::string& bytes, const std::string& what);
  // Writes it in habitat-sim's format (version 2, the settings included).
  void save(const std::string& path) const;

  ~NavMesh();
  NavMesh(const NavMesh&) = delete;
  NavMesh& operator=(const NavMesh&) = delete;

  const NavMeshSettings& settings() const { return settings_; }
  const Box3f& bounds_m() const { return bounds_m_; }
  size_t polygon_count() const { return poly_island_.size(); }
  // Islands, largest area first.
  const std::vector<NavIsland>& islands() const { return islands_; }
  double navigable_area_m2() const;
  // bytes of Detour tile data (what a .navmesh file holds, less its headers)
  size_t data_bytes() const;

  const dtNavMesh& detour() const { return *mesh_; }
  // The island of a Detour polygon reference; -1 for none.
  int island_of_ref(std::uint32_t ref) const;

 private:
  friend class NavMeshQuery;
  NavMesh() = default;
  // Islands and areas from the links; zero-area polygons disabled (as
  // habitat-sim's initNavQuery does).
  void index_polygons();

  NavMeshSettings settings_;
  dtNavMesh* mesh_ = nullptr;
  Box3f bounds_m_;
  std::vector<int> poly_island_;       // by polygon (navmesh_polygons.hpp numbering)
  std::vector<size_t> polygon_offsets_;  // first polygon of each tile slot
  std::vector<NavIsland> islands_;
  // cumulative polygon areas (polygon, area up to and with it), of the whole
  // navmesh and of each island: random points are drawn by area
  std::vector<std::pair<size_t, double>> area_cdf_;
  std::vector<std::vector<std::pair<size_t, double>>> island_area_cdf_;
};

// A step of the agent body along the navmesh surface (habitat-sim tryStep).
struct NavStep {
  Vec3f position_m = Vec3f::Zero();  // where the step ends, on the surface
  bool collided = false;             // moved less than asked (Habitat's rule)
};

// Ends snapped once, for many distance_to_nearest calls to the same ends (a
// planner's goal view points): NavMeshQuery::snap_ends.
struct NavEnds {
  std::vector<Vec3f> points_m;        // as given
  std::vector<std::uint32_t> refs;    // their polygons, 0 where an end snaps nowhere
  std::vector<Vec3f> snapped_m;       // their snapped points
  std::vector<int> islands;           // their islands, -1 where an end snaps nowhere
};

// Queries on one NavMesh; not thread-safe, one per thread. The NavMesh must
// outlive it.
class NavMeshQuery {
 public:
  explicit NavMeshQuery(std::shared_ptr<const NavMesh> navmesh);
  ~NavMeshQuery();
  NavMeshQuery(const NavMeshQuery&) = delete;
  NavMeshQuery& operator=(const NavMeshQuery&) = delete;

  const NavMesh& navmesh() const { return *navmesh_; }

  // The nearest point of the navmesh within half-extents (2, 4, 2) m of p
  // (on `island` only when it is >= 0); nullopt when there is none.
  std::optional<Vec3f> snap_point(const Vec3f& p_m, int island = -1);
  // The island p snaps to; -1 when it snaps to none.
  int island_of(const Vec3f& p_m);
  // Habitat's isNavigable: p snaps within 1 cm horizontally and
  // `max_y_delta_m` vertically.
  bool is_navigable(const Vec3f& p_m, double max_y_delta_m = 0.5);

  // Geodesic distance in metres; nullopt when an end does not snap or the
  // ends are not connected.
  std::optional<double> distance(const Vec3f& from_m, const Vec3f& to_m);
  // The geodesic distance to the nearest of `ends` (ends that do not snap
  // are skipped, as habitat-sim >= 0.2.4 does); *nearest_index is its index.
  std::optional<double> distance_to_nearest(const Vec3f& from_m, const std::vector<Vec3f>& ends,
                                            size_t* nearest_index = nullptr);
  // The same with the ends snapped beforehand (the same answer, without
  // snapping the ends again on every call).
  NavEnds snap_ends(const std::vector<Vec3f>& ends);
  std::optional<double> distance_to_nearest(const Vec3f& from_m, const NavEnds& ends, size_t* nearest_index = nullptr);
  // The straight path's points, from the start to the end, empty when unreachable.
  std::vector<Vec3f> shortest_path(const Vec3f& from_m, const Vec3f& to_m);

  // A uniformly drawn point of the navmesh (on `island` when >= 0), from
  // `random`; nullopt after `max_tries` failures.
  std::optional<Vec3f> random_point(std::mt19937_64* random, int island = -1, int max_tries = 10);

  // Moves from `start` towards `end` over the surface: with sliding, along
  // the walls (habitat-sim's tryStep); without, stopping at the first wall
  // the segment meets (tryStepNoSliding). The result's y is the surface's.
  NavStep try_step(const Vec3f& start_m, const Vec3f& end_m, bool allow_sliding);

 private:
  struct Snap;
  bool snap(const Vec3f& p_m, int island, Snap* out);
  std::optional<double> path_between(const Snap& from, const Vec3f& from_m, const Snap& to, const Vec3f& to_m,
                                     std::vector<Vec3f>* points);

  std::shared_ptr<const NavMesh> navmesh_;
  dtNavMeshQuery* query_ = nullptr;
  std::unique_ptr<navmesh_detail::PolygonIndex> polygons_;  // random points' triangles
};

// A scene's navmesh file, as habitat-sim looks for it beside the mesh:
// <dir>/<NAME>.navmesh or <dir>/<NAME>.basis.navmesh, NAME the mesh's file
// name without its extension and without a ".basis" before it
// ("TEEsavR23oF.basis.glb" -> TEEsavR23oF.basis.navmesh); nullopt when none exists.
std::optional<std::string> navmesh_file_beside(const std::string& mesh_path);

// Where a scene's navmesh comes from.
enum class NavMeshSource {
  automatic,  // the file beside the mesh when it has the settings asked, else baked
  bake,       // baked from the mesh with the settings, a file beside it ignored
};

struct SceneNavMesh {
  std::shared_ptr<const NavMesh> navmesh;
  std::string file;      // the .navmesh read; empty when baked
  double seconds = 0.0;  // to bake or read it
};

// The navmesh of a scene's triangles (y up): read from the file beside
// `mesh_path` when its settings equal `settings`, else baked (a file with
// other settings gets a warning naming the first difference). A file whose
// bounds do not overlap the mesh's in x-z is an error naming it. Errors
// start with `name`.
SceneNavMesh navmesh_for_scene(const TriangleMesh& mesh, const std::string& mesh_path, const std::string& name,
                               const NavMeshSettings& settings, NavMeshSource source);

}  // namespace stegnav::sim
