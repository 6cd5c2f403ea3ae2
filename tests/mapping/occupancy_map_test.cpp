// The occupancy map from synthetic depth frames whose geometry is known:
// a floor at y = 0 and one wall plane, ray-traced here pixel by pixel; and
// its fast path against plain OctoMap on views rendered in a generated house.
#include "stegnav/mapping/occupancy_map.hpp"

#include <catch2/catch.hpp>
#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <set>
#include <utility>

#include <nlohmann/json.hpp>

#include "stegnav/scene/house_generator.hpp"
#include "sim/nav_test_scenes.hpp"
#include "stegnav/sim/renderer.hpp"
#include "stegnav/sim/scene_loader.hpp"

namespace stegnav::mapping {
namespace {

// The wall x = coordinate (axis 0) or z = coordinate (axis 2), from
// bottom_m to top_m above the floor.
struct WallPlane {
  int axis = 2;
  float coordinate_m = -3.05f;
  float bottom_m = 0.0f;
  float top_m = 2.5f;
  bool floor = true;  // the floor y = 0 is there too
};

// z-depth of the first hit of each pixel's ray with the floor (y = 0) or
// the wall; 0 where neither is hit (the sky).
DepthImage render_planes(const Camera& camera, const WallPlane& wall) {
  DepthImage depth(camera.intrinsics.width_px, camera.intrinsics.height_px, 0.0f);
  const Eigen::Matrix3f R = camera.R_world_camera();
  const Vec3f o = camera.pose.position_m;
  for (int y = 0; y < depth.height(); ++y) {
    for (int x = 0; x < depth.width(); ++x) {
      const Vec3f d = R * camera.ray_camera(x, y);  // t along it is the z-depth
      std::optional<float> best;
      if (wall.floor && d.y() < 0.0f) best = -o.y() / d.y();
      const float t_wall = (wall.coordinate_m - o[wall.axis]) / d[wall.axis];
      if (t_wall > 0.0f && (!best || t_wall < *best)) {
        const float y_hit = o.y() + t_wall * d.y();
        if (y_hit >= wall.bottom_m && y_hit <= wall.top_m) best = t_wall;
      }
      if (best) depth.at(x, y) = *best;
    }
  }
  return depth;
}

View view_of(const CameraPose& pose, const WallPlane& wall, int size_px = 256) {
  View view;
  view.camera.intrinsics = CameraIntrinsics{size_px, size_px, 90.0};
  view.camera.pose = pose;
  view.depth = render_planes(view.camera, wall);
  return view;
}

Cell cell_at(const OccupancyGrid2D& grid, float x_m, float z_m) {
  const CellIndex c = grid.cell_of(x_m, z_m);
  return grid.contains(c) ? grid.at(c) : Cell::unexplored;
}

// The occupancy map as computed before the column cache: hash-set
// deduplication, eager OctoMap updates (inner nodes and pruning after every
// update) and one octree search per voxel of a column in grid(). The fast
// path must give the same statistics and grids.
class ReferenceOccupancy {
 public:
  explicit ReferenceOccupancy(const OccupancyMapConfig& c) : config_(c), tree_(c.resolution_m) {
    tree_.setProbHit(c.hit_probability);
    tree_.setProbMiss(c.miss_probability);
  }

  IntegrateStats integrate(const View& view, float floor_y_m) {
    IntegrateStats stats;
    const Camera& camera = view.camera;
    const float r = static_cast<float>(config_.resolution_m);
    const int floor_lo = tree_.coordToKey(floor_y_m - config_.resolution_m);
    const int top = tree_.coordToKey(floor_y_m + config_.agent_height_m);
    const float y_lo = static_cast<float>(tree_.keyToCoord(static_cast<octomap::key_type>(floor_lo))) - 0.5f * r + 1e-4f;
    const float y_hi = static_cast<float>(tree_.keyToCoord(static_cast<octomap::key_type>(top))) + 0.5f * r - 1e-4f;
    const Eigen::Matrix3f R = camera.R_world_camera();
    const Vec3f origin = camera.pose.position_m;
    const float max_range = static_cast<float>(config_.max_range_m);
    const int stride = config_.pixel_stride;
    octomap::KeySet free_keys, occupied_keys, free_ends;
    octomap::KeyRay key_ray;
    for (int y = stride / 2; y < view.depth.height(); y += stride) {
      for (int x = stride / 2; x < view.depth.width(); x += stride) {
        const float d = view.depth.at(x, y);
        if (!(d > 0.0f) || !std::isfinite(d)) continue;
        ++stats.pixels_used;
        const Vec3f p_camera = camera.ray_camera(x, y) * d;
        const float range = p_camera.norm();
        const bool hit = range <= max_range;
        const Vec3f end = origin + R * (hit ? p_camera : Vec3f(p_camera * (max_range / range)));
        // clip to the slab [y_lo, y_hi]
        const float dy = end.y() - origin.y();
        float t0 = 0.0f, t1 = 1.0f;
        if (std::fabs(dy) < 1e-9f) {
          if (origin.y() < y_lo || origin.y() > y_hi) continue;
        } else {
          float ta = (y_lo - origin.y()) / dy, tb = (y_hi - origin.y()) / dy;
          if (ta > tb) std::swap(ta, tb);
          t0 = std::max(0.0f, ta);
          t1 = std::min(1.0f, tb);
          if (!(t0 < t1)) continue;
        }
        const Vec3f a = origin + t0 * (end - origin), b = origin + t1 * (end - origin);
        const bool ends_inside = hit && end.y() >= y_lo && end.y() <= y_hi;
        octomap::OcTreeKey end_key;
        if (!tree_.coordToKeyChecked(octomap::point3d(b.x(), b.y(), b.z()), end_key)) continue;
        octomap::KeySet& ends = ends_inside ? occupied_keys : free_ends;
        if (!ends.insert(end_key).second) continue;
        ++stats.rays_cast;
        if (tree_.computeRayKeys(octomap::point3d(a.x(), a.y(), a.z()), octomap::point3d(b.x(), b.y(), b.z()),
                                 key_ray)) {
          free_keys.insert(key_ray.begin(), key_ray.end());
        }
      }
    }
    for (const octomap::OcTreeKey& k : free_keys) {
      if (occupied_keys.count(k) != 0) continue;
      tree_.updateNode(k, false);
      columns_.emplace(k[0], k[2]);
      ++stats.free_updates;
    }
    for (const octomap::OcTreeKey& k : occupied_keys) {
      tree_.updateNode(k, true);
      columns_.emplace(k[0], k[2]);
      ++stats.occupied_updates;
    }
    return stats;
  }

  void mark_footprint(const Vec3f& p, float radius_m) {
    const int kx = tree_.coordToKey(p.x()), kz = tree_.coordToKey(p.z());
    const int reach = static_cast<int>(std::ceil(radius_m / config_.resolution_m));
    for (int dz = -reach; dz <= reach; ++dz) {
      for (int dx = -reach; dx <= reach; ++dx) {
        const double cx = tree_.keyToCoord(static_cast<octomap::key_type>(kx + dx));
        const double cz = tree_.keyToCoord(static_cast<octomap::key_type>(kz + dz));
        if (std::hypot(cx - p.x(), cz - p.z()) > radius_m) continue;
        footprint_.emplace(kx + dx, kz + dz);
        columns_.emplace(kx + dx, kz + dz);
      }
    }
  }

  OccupancyGrid2D grid(float floor_y_m) const {
    const int floor_lo = tree_.coordToKey(floor_y_m - config_.resolution_m);
    const int obstacle_lo = tree_.coordToKey(floor_y_m + config_.min_obstacle_height_m);
    const int top = tree_.coordToKey(floor_y_m + config_.agent_height_m);
    std::vector<std::pair<std::pair<int, int>, Cell>> known;
    int x_lo = std::numeric_limits<int>::max(), x_hi = std::numeric_limits<int>::min();
    int z_lo = x_lo, z_hi = x_hi;
    for (const auto& [kx, kz] : columns_) {
      bool any = false, occupied = false;
      for (int ky = floor_lo; ky <= top && !occupied; ++ky) {
        const octomap::OcTreeNode* node =
            tree_.search(octomap::OcTreeKey(static_cast<octomap::key_type>(kx), static_cast<octomap::key_type>(ky),
                                            static_cast<octomap::key_type>(kz)));
        if (node == nullptr) continue;
        any = true;
        occupied = ky >= obstacle_lo && tree_.isNodeOccupied(node);
      }
      const Cell cell = occupied ? Cell::occupied
                                 : any || footprint_.count({kx, kz}) != 0 ? Cell::free : Cell::unexplored;
      if (cell == Cell::unexplored) continue;
      known.push_back({{kx, kz}, cell});
      x_lo = std::min(x_lo, kx);
      x_hi = std::max(x_hi, kx);
      z_lo = std::min(z_lo, kz);
      z_hi = std::max(z_hi, kz);
    }
    const float res = static_cast<float>(config_.resolution_m);
    if (known.empty()) return OccupancyGrid2D(0, 0, res, 0.0f, 0.0f);
    const int margin = config_.grid_margin_cells;
    const auto lower_edge = [&](int key) {
      return static_cast<float>(tree_.keyToCoord(static_cast<octomap::key_type>(key)) - 0.5 * config_.resolution_m);
    };
    OccupancyGrid2D out(x_hi - x_lo + 1 + 2 * margin, z_hi - z_lo + 1 + 2 * margin, res,
                        lower_edge(x_lo - margin), lower_edge(z_lo - margin));
    for (const auto& [key, cell] : known) out.set(CellIndex{key.first - x_lo + margin, key.second - z_lo + margin}, cell);
    return out;
  }

  size_t leaf_count() const { return tree_.getNumLeafNodes(); }

 private:
  OccupancyMapConfig config_;
  octomap::OcTree tree_;
  std::set<std::pair<int, int>> columns_;    // (x, z) keys ever updated or stood on
  std::set<std::pair<int, int>> footprint_;  // (x, z) keys the body stood on
};

// The two grids are the same map: extent, origin and every cell.
void require_same_grid(const OccupancyGrid2D& fast, const OccupancyGrid2D& reference) {
  REQUIRE(fast.cols() == reference.cols());
  REQUIRE(fast.rows() == reference.rows());
  CHECK(fast.origin_x_m() == reference.origin_x_m());
  CHECK(fast.origin_z_m() == reference.origin_z_m());
  size_t differing = 0;
  for (size_t i = 0; i < fast.cells().size(); ++i) differing += fast.cells()[i] != reference.cells()[i];
  CHECK(differing == 0);
}

}  // namespace

TEST_CASE("occupancy map: a wall seen at 3.05 m is occupied, the floor before it free, behind it unexplored",
          "[mapping]") {
  OccupancyMap map;
  const View view = view_of(CameraPose{Vec3f(0.0f, 1.5f, 0.0f), 0.0, 0.0}, WallPlane{2, -3.05f});
  const IntegrateStats stats = map.integrate(view, 0.0f);
  // every sampled pixel with a reading (stride 4: pixels 2, 6, ..., 254)
  size_t readings = 0;
  for (int y = 2; y < 256; y += 4) {
    for (int x = 2; x < 256; x += 4) readings += view.depth.at(x, y) > 0.0f;
  }
  CHECK(readings > 64 * 32);  // the lower half and part of the upper half
  CHECK(stats.pixels_used == readings);
  CHECK(stats.occupied_updates > 0);
  const OccupancyGrid2D grid = map.grid(0.0f);
  REQUIRE_FALSE(grid.empty());
  // the wall's row, across the view at that range
  for (float x = -2.5f; x <= 2.5f; x += 0.1f) {
    INFO("x = " << x);
    CHECK(cell_at(grid, x, -3.05f) == Cell::occupied);
  }
  // between the camera and the wall, inside the 90 degree view
  for (float z = -2.85f; z >= -2.85f && z <= -0.45f; z += 0.1f) {
    for (float x = -0.75f * -z; x <= 0.75f * -z; x += 0.1f) {
      INFO("x = " << x << ", z = " << z);
      CHECK(cell_at(grid, x, z) == Cell::free);
    }
  }
  // behind the wall, outside the view, and behind the camera
  CHECK(cell_at(grid, 0.05f, -3.35f) == Cell::unexplored);
  CHECK(cell_at(grid, 1.05f, -4.05f) == Cell::unexplored);
  CHECK(cell_at(grid, 2.55f, -1.05f) == Cell::unexplored);
  CHECK(cell_at(grid, 0.05f, 0.55f) == Cell::unexplored);
  CHECK(grid.count(Cell::occupied) >= 51);
  // the grid spans the known extent plus the margin
  const int margin = OccupancyMapConfig{}.grid_margin_cells;
  for (int row = 0; row < margin; ++row) {
    for (int col = 0; col < grid.cols(); ++col) REQUIRE(grid.at(CellIndex{col, row}) == Cell::unexplored);
  }
}

TEST_CASE("occupancy map: a camera turned and tilted maps the wall in world coordinates", "[mapping]") {
  // yaw 90 looks along -x; tilted down 30 degrees from 1.5 m
  OccupancyMap map;
  const View view = view_of(CameraPose{Vec3f(1.0f, 1.5f, 2.0f), 90.0, -30.0}, WallPlane{0, -1.55f});
  map.integrate(view, 0.0f);
  const OccupancyGrid2D grid = map.grid(0.0f);
  for (float z = 1.45f; z <= 2.55f; z += 0.1f) {
    INFO("z = " << z);
    CHECK(cell_at(grid, -1.55f, z) == Cell::occupied);
    CHECK(cell_at(grid, -0.45f, z) == Cell::free);
    CHECK(cell_at(grid, -1.95f, z) == Cell::unexplored);
  }
  // nothing occupied except the wall's column x in [-1.6, -1.5)
  for (size_t i = 0; i < grid.cells().size(); ++i) {
    if (grid.cells()[i] != Cell::occupied) continue;
    CHECK(grid.center_xz(grid.cell_at(i)).x() == Approx(-1.55f).margin(1e-3));
  }
}

TEST_CASE("occupancy map: missing readings clear nothing, readings beyond range clear up to it", "[mapping]") {
  OccupancyMapConfig config;
  config.max_range_m = 3.0;
  OccupancyMap map(config);
  // a wall 6.05 m away and no floor; then no readings at all
  const View view = view_of(CameraPose{Vec3f(0.0f, 1.5f, 0.0f), 0.0, 0.0}, WallPlane{2, -6.05f, 0.0f, 2.5f, false});
  View blank = view;
  for (int y = 0; y < blank.depth.height(); ++y) {
    for (int x = 0; x < blank.depth.width(); ++x) blank.depth.at(x, y) = 0.0f;
  }
  CHECK(map.integrate(blank, 0.0f).pixels_used == 0);
  CHECK(map.grid(0.0f).empty());
  const IntegrateStats stats = map.integrate(view, 0.0f);
  CHECK(stats.occupied_updates == 0);  // the wall lies beyond the range
  const OccupancyGrid2D grid = map.grid(0.0f);
  CHECK(grid.count(Cell::occupied) == 0);
  CHECK(cell_at(grid, 0.05f, -2.45f) == Cell::free);  // under rays within range
  CHECK(cell_at(grid, 0.05f, -3.55f) == Cell::unexplored);
  CHECK(cell_at(grid, 0.05f, -6.05f) == Cell::unexplored);
}

TEST_CASE("occupancy map: the obstacle band is relative to the floor under the agent", "[mapping]") {
  // a 0.3 m curb at z = -2.05; an overhang from 1.6 m up at z = -1.05
  OccupancyMap map;
  const CameraPose pose{Vec3f(0.0f, 1.5f, 0.0f), 0.0, -20.0};
  View curb = view_of(pose, WallPlane{2, -2.05f, 0.0f, 0.3f});
  map.integrate(curb, 0.0f);
  const OccupancyGrid2D low = map.grid(0.0f);
  CHECK(cell_at(low, 0.05f, -2.05f) == Cell::occupied);  // the curb blocks a body on y = 0
  CHECK(low.count(Cell::occupied) > 20);
  OccupancyMap overhang;
  overhang.integrate(view_of(pose, WallPlane{2, -1.05f, 1.6f, 2.5f}), 0.0f);
  const OccupancyGrid2D under = overhang.grid(0.0f);
  CHECK(cell_at(under, 0.05f, -1.05f) == Cell::free);  // the overhang is above the body
  CHECK(under.count(Cell::occupied) == 0);
  // for a floor at 0.3 m the curb is below the obstacle band
  OccupancyMap raised;
  raised.integrate(curb, 0.3f);
  const OccupancyGrid2D high = raised.grid(0.3f);
  CHECK(cell_at(high, 0.05f, -2.05f) == Cell::free);
  CHECK(high.count(Cell::occupied) == 0);
  // asking the first map for another band recomputes every column; back to
  // the first band gives the first answer
  map.grid(0.3f);
  CHECK(map.grid(0.0f).cells() == low.cells());
}

TEST_CASE("occupancy map: the body's footprint is free, occupied evidence wins", "[mapping]") {
  OccupancyMap map;
  map.mark_footprint(Vec3f(0.0f, 0.0f, 0.0f), 0.18f);
  const OccupancyGrid2D grid = map.grid(0.0f);
  CHECK(cell_at(grid, 0.05f, 0.05f) == Cell::free);
  CHECK(cell_at(grid, -0.05f, -0.05f) == Cell::free);
  CHECK(cell_at(grid, 0.25f, 0.05f) == Cell::unexplored);
  CHECK(grid.count(Cell::free) == 12);  // cell centres within 0.18 m of the origin
}

TEST_CASE("occupancy map: incremental grids equal a grid from scratch", "[mapping]") {
  OccupancyMap incremental, batch;
  std::vector<View> views;
  for (int k = 0; k < 6; ++k) {
    views.push_back(view_of(CameraPose{Vec3f(0.3f * k, 1.5f, 0.0f), 20.0 * k - 50.0, -20.0}, WallPlane{2, -3.05f}, 128));
  }
  for (const View& v : views) {
    incremental.integrate(v, 0.0f);
    incremental.grid(0.0f);  // the cache is refreshed after every frame
  }
  for (const View& v : views) batch.integrate(v, 0.0f);
  const OccupancyGrid2D a = incremental.grid(0.0f), b = batch.grid(0.0f);
  REQUIRE(a.cols() == b.cols());
  REQUIRE(a.rows() == b.rows());
  CHECK(a.origin_x_m() == b.origin_x_m());
  CHECK(a.cells() == b.cells());
}

TEST_CASE("occupancy map: the fast path gives plain OctoMap's statistics, grids and leaves on rendered house views",
          "[mapping]") {
  // a generated house, rendered depth of look-arounds at its navigable points
  scene::GeneratorConfig generator;
  generator.plan.min_rooms = 3;
  generator.plan.max_rooms = 4;
  const scene::GeneratedHouse house = scene::generate_house(11, generator, scene::make_generator_catalog(generator));
  const auto caster = std::make_shared<const sim::RayCaster>(
      sim::make_scene_asset(house.name, house.house.mesh, house.house.triangle_instance, house.house.semantics));
  const auto navmesh = sim::nav_test::navmesh_of(*caster, sim::goat_navmesh_settings());
  sim::RenderConfig render_config;
  render_config.threads = 1;
  const auto renderer = sim::make_renderer(sim::RendererKind::embree_raw_depth, caster, render_config);
  const std::vector<Vec3f> poses = sim::nav_test::spread_points(*navmesh, 1.5f, 10);  // island points 1.5 m apart
  REQUIRE(poses.size() == 10);

  // the paper's look-around (HFOV 120, pitch -30) and a level HFOV 90 one in
  // turn, 140 frames (over four of the fast path's tree maintenances); the
  // last two look-arounds on a floor 0.8 m up, which moves the slab
  OccupancyMapConfig config;
  OccupancyMap fast(config);
  ReferenceOccupancy reference(config);
  sim::Frame frame;
  size_t unchanged = 0, changes = 0;
  for (size_t i = 0; i < 2 * poses.size(); ++i) {
    const Vec3f& feet = poses[i % poses.size()];
    const float floor_y = feet.y() + (i + 2 >= 2 * poses.size() ? 0.8f : 0.0f);
    View view;
    view.camera.intrinsics = CameraIntrinsics{256, 256, i % 2 == 0 ? 120.0 : 90.0};
    for (int k = 0; k < 7; ++k) {
      view.camera.pose = CameraPose{feet + Vec3f(0.0f, 1.5f, 0.0f), 40.0 * k + 13.0 * i, i % 2 == 0 ? -30.0 : 0.0};
      renderer->render(view.camera, &frame);
      view.depth = frame.depth;
      const IntegrateStats a = fast.integrate(view, floor_y), b = reference.integrate(view, floor_y);
      INFO("look-around " << i << ", view " << k);
      REQUIRE(a.pixels_used == b.pixels_used);
      REQUIRE(a.rays_cast == b.rays_cast);
      REQUIRE(a.free_updates == b.free_updates);
      REQUIRE(a.occupied_updates == b.occupied_updates);
      unchanged += a.unchanged_updates;
      changes += a.free_updates + a.occupied_updates - a.unchanged_updates;
    }
    fast.mark_footprint(feet, 0.18f);
    reference.mark_footprint(feet, 0.18f);
    INFO("look-around " << i);
    require_same_grid(fast.grid(floor_y), reference.grid(floor_y));
  }
  // both kinds of update happened: changes and skipped clamped voxels
  CHECK(changes > 10000);
  CHECK(unchanged > 10000);
  // another band, and back (the cache recomputes every column)
  for (const float dy : {0.3f, -0.2f, 0.0f}) {
    INFO("band at floor + " << dy);
    require_same_grid(fast.grid(poses[0].y() + dy), reference.grid(poses[0].y() + dy));
  }
  // the same octree: eager pruning and the fast path's prune give one leaf count
  CHECK(fast.leaf_count() == reference.leaf_count());
}

TEST_CASE("occupancy map config is read strictly", "[mapping]") {
  const auto parse = [](const char* text) {
    const nlohmann::json json = nlohmann::json::parse(text);
    return read_occupancy_map_config(JsonFields(json, "map.json"));
  };
  const OccupancyMapConfig c = parse(R"({"pixel_stride": 2, "max_range_m": 4.5})");
  CHECK(c.pixel_stride == 2);
  CHECK(c.max_range_m == 4.5);
  CHECK(c.resolution_m == OccupancyMapConfig{}.resolution_m);
  CHECK_THROWS_WITH(parse(R"({"pixel_strid": 2})"), "map.json: pixel_strid: unknown field");
  CHECK_THROWS_WITH(parse(R"({"pixel_stride": 0})"), "map.json: pixel_stride = 0: must be in [1, 64]");
  CHECK_THROWS_WITH(parse(R"({"agent_height_m": 0.1})"),
                    "map.json: agent_height_m = 0.1: must be in (min_obstacle_height_m, 5]");
  OccupancyMapConfig bad;
  bad.resolution_m = 0.0;
  CHECK_THROWS_WITH(OccupancyMap(bad), "occupancy map: resolution_m = 0: must be in [0.02, 1]");
}

}  // namespace stegnav::mapping
