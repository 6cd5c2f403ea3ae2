#include "stegnav/mapping/occupancy_map.hpp"

#include "stegnav/core/config_fields.hpp"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "occupancy_columns.hpp"

namespace stegnav::mapping {
namespace {

// OctoMap's inner nodes are brought up to date and pruned every this many
// frames (updates are lazy; nothing here reads an inner node).
constexpr int kMaintainEveryFrames = 32;

// Part of the segment a -> b (t in [0, 1]) with y in [y_lo, y_hi]; false when none.
bool clip_to_slab(const Vec3f& a, const Vec3f& b, float y_lo, float y_hi, float* t0, float* t1) {
  const float dy = b.y() - a.y();
  *t0 = 0.0f;
  *t1 = 1.0f;
  if (std::fabs(dy) < 1e-9f) return a.y() >= y_lo && a.y() <= y_hi;
  float ta = (y_lo - a.y()) / dy, tb = (y_hi - a.y()) / dy;
  if (ta > tb) std::swap(ta, tb);
  *t0 = std::max(0.0f, ta);
  *t1 = std::min(1.0f, tb);
  return *t0 < *t1;
}

octomap::point3d to_octomap(const Vec3f& p) { return octomap::point3d(p.x(), p.y(), p.z()); }

}  // namespace

struct OccupancyMap::Impl {
  explicit Impl(const OccupancyMapConfig& c) : tree(c.resolution_m) {
    tree.setProbHit(c.hit_probability);
    tree.setProbMiss(c.miss_probability);
  }

  octomap::OcTree tree;
  // 2D states and a copy of every inserted voxel's log-odds (see occupancy_columns.hpp)
  mutable ColumnCache columns;
  int frames_since_maintenance = 0;
  // scratch reused between frames
  std::vector<float> ray_x, ray_y;  // camera-frame ray components of the sampled columns and rows
  std::vector<octomap::OcTreeKey> free_keys, occupied_keys;
  octomap::KeyRay key_ray;

  Band band(float floor_y_m, const OccupancyMapConfig& c) const {
    const double r = c.resolution_m;
    return Band{tree.coordToKey(floor_y_m - r), tree.coordToKey(floor_y_m + c.min_obstacle_height_m),
                tree.coordToKey(floor_y_m + c.agent_height_m)};
  }

  // The cache index of voxel k, growing the cache when k lies outside it
  // (by 32 columns and 4 layers a side, so rarely; marks survive the growth).
  size_t voxel(const octomap::OcTreeKey& k) {
    if (!columns.contains(k[0], k[1], k[2])) {
      KeyBox box;
      box.extend(k[0] - 1, k[1] - 1, k[2] - 1);
      box.extend(k[0] + 1, k[1] + 1, k[2] + 1);
      columns.ensure(box);
    }
    return columns.voxel(k[0], k[1], k[2]);
  }

  // One sensor-model update of voxel k (cache index v); false when the voxel
  // is clamped at the bound the update pushes towards, where OctoMap's
  // updateNode would return without a change (found here without its search).
  bool update(const octomap::OcTreeKey& k, size_t v, bool hit) {
    float& l = columns.log_odds(v);
    if (!std::isnan(l) && (hit ? l >= tree.getClampingThresMaxLog() : l <= tree.getClampingThresMinLog())) {
      return false;
    }
    const octomap::OcTreeNode* node =
        tree.updateNode(k, hit ? tree.getProbHitLog() : tree.getProbMissLog(), /*lazy_eval=*/true);
    l = node->getLogOdds();
    columns.touch(columns.column_of_voxel(v));
    return true;
  }

  // Inner-node occupancy and pruning, skipped by the lazy updates.
  void maintain() {
    tree.updateInnerOccupancy();
    tree.prune();
    frames_since_maintenance = 0;
  }
};

void OccupancyMapConfig::validate(const std::string& where) const {
  const auto require = [&](bool ok, const char* field, double value, const char* requirement) {
    if (!ok) throw Error(cat(where, ": ", field, " = ", value, ": must be ", requirement));
  };
  require(resolution_m >= 0.02 && resolution_m <= 1.0, "resolution_m", resolution_m, "in [0.02, 1]");
  require(max_range_m > 0.0 && max_range_m <= 100.0, "max_range_m", max_range_m, "in (0, 100]");
  require(pixel_stride >= 1 && pixel_stride <= 64, "pixel_stride", pixel_stride, "in [1, 64]");
  require(min_obstacle_height_m > 0.0 && min_obstacle_height_m <= 1.0, "min_obstacle_height_m",
          min_obstacle_height_m, "in (0, 1]");
  require(agent_height_m > min_obstacle_height_m && agent_height_m <= 5.0, "agent_height_m", agent_height_m,
          "in (min_obstacle_height_m, 5]");
  require(grid_margin_cells >= 0 && grid_margin_cells <= 1000, "grid_margin_cells", grid_margin_cells,
          "in [0, 1000]");
  require(hit_probability > 0.5 && hit_probability < 1.0, "hit_probability", hit_probability, "in (0.5, 1)");
  require(miss_probability > 0.0 && miss_probability < 0.5, "miss_probability", miss_probability, "in (0, 0.5)");
}

OccupancyMapConfig read_occupancy_map_config(JsonFields fields) {
  OccupancyMapConfig c;
  read_config_fields(&fields, &c);
  c.validate(fields.section());
  return c;
}

OccupancyMap::OccupancyMap(OccupancyMapConfig config) : config_(config) {
  config_.validate("occupancy map");
  impl_ = std::make_unique<Impl>(config_);
}

OccupancyMap::~OccupancyMap() = default;
OccupancyMap::OccupancyMap(OccupancyMap&&) noexcept = default;
OccupancyMap& OccupancyMap::operator=(OccupancyMap&&) noexcept = default;

IntegrateStats OccupancyMap::integrate(const View& view, float floor_y_m) {
  Impl& m = *impl_;
  IntegrateStats stats;
  const DepthImage& depth = view.depth;
  const Camera& camera = view.camera;
  STEGNAV_CHECK(depth.width() == camera.intrinsics.width_px && depth.height() == camera.intrinsics.height_px,
                "depth image and camera intrinsics differ in size");
  const Band band = m.band(floor_y_m, config_);
  // the slab of the floor layer and the band, a hair inside its outer voxel faces
  const float r = static_cast<float>(config_.resolution_m);
  const float y_lo = static_cast<float>(m.tree.keyToCoord(static_cast<octomap::key_type>(band.floor_lo))) -
                     0.5f * r + 1e-4f;
  const float y_hi =
      static_cast<float>(m.tree.keyToCoord(static_cast<octomap::key_type>(band.top))) + 0.5f * r - 1e-4f;
  const Eigen::Matrix3f R = camera.R_world_camera();
  const Vec3f origin = camera.pose.position_m;
  const float max_range = static_cast<float>(config_.max_range_m);
  const int stride = config_.pixel_stride;
  // Camera::ray_camera's terms per column and row, computed as it does
  const double f = camera.intrinsics.focal_px();
  const double cx = 0.5 * camera.intrinsics.width_px, cy = 0.5 * camera.intrinsics.height_px;
  m.ray_x.clear();
  m.ray_y.clear();
  for (int x = stride / 2; x < depth.width(); x += stride) m.ray_x.push_back(static_cast<float>((x + 0.5 - cx) / f));
  for (int y = stride / 2; y < depth.height(); y += stride) {
    m.ray_y.push_back(static_cast<float>(-(y + 0.5 - cy) / f));
  }

  // the sampled pixels' rays clipped to the slab, one per endpoint voxel (the
  // first pixel's in scan order; ends inside the slab and other ends
  // separately); the voxels a cast ray crosses are queued as free once
  m.columns.begin_frame();
  m.free_keys.clear();
  m.occupied_keys.clear();
  for (size_t row = 0; row < m.ray_y.size(); ++row) {
    const int y = stride / 2 + static_cast<int>(row) * stride;
    for (size_t col = 0; col < m.ray_x.size(); ++col) {
      const int x = stride / 2 + static_cast<int>(col) * stride;
      const float d = depth.at(x, y);
      if (!(d > 0.0f) || !std::isfinite(d)) continue;
      ++stats.pixels_used;
      const Vec3f p_camera = Vec3f(m.ray_x[col], m.ray_y[row], -1.0f) * d;
      const float range = p_camera.norm();
      const bool hit = range <= max_range;
      const Vec3f end = origin + R * (hit ? p_camera : Vec3f(p_camera * (max_range / range)));
      float t0 = 0.0f, t1 = 1.0f;
      if (!clip_to_slab(origin, end, y_lo, y_hi, &t0, &t1)) continue;
      const octomap::point3d a = to_octomap(origin + t0 * (end - origin)), b = to_octomap(origin + t1 * (end - origin));
      const bool ends_inside = hit && end.y() >= y_lo && end.y() <= y_hi;
      octomap::OcTreeKey end_key;
      if (!m.tree.coordToKeyChecked(b, end_key)) continue;
      const std::uint32_t end_mark = ends_inside ? kMarkOccupiedEnd : kMarkFreeEnd;
      const size_t end_voxel = m.voxel(end_key);
      if (m.columns.marks(end_voxel) & end_mark) continue;  // a ray to this voxel is cast already
      m.columns.add_marks(end_voxel, end_mark);
      if (ends_inside) m.occupied_keys.push_back(end_key);
      ++stats.rays_cast;
      if (!m.tree.computeRayKeys(a, b, m.key_ray)) continue;
      for (const octomap::OcTreeKey& k : m.key_ray) {
        const size_t v = m.voxel(k);
        if (m.columns.marks(v) & kMarkCrossed) continue;
        m.columns.add_marks(v, kMarkCrossed);
        m.free_keys.push_back(k);
      }
    }
  }

  // octree updates: free along the rays, occupied at the ends (a voxel both
  // crossed and hit in this frame counts as hit)
  for (const octomap::OcTreeKey& k : m.free_keys) {
    const size_t v = m.voxel(k);
    if (m.columns.marks(v) & kMarkOccupiedEnd) continue;
    ++stats.free_updates;
    if (!m.update(k, v, false)) ++stats.unchanged_updates;
  }
  for (const octomap::OcTreeKey& k : m.occupied_keys) {
    ++stats.occupied_updates;
    if (!m.update(k, m.voxel(k), true)) ++stats.unchanged_updates;
  }
  if (++m.frames_since_maintenance >= kMaintainEveryFrames) m.maintain();
  return stats;
}

void OccupancyMap::mark_footprint(const Vec3f& position_m, float radius_m) {
  Impl& m = *impl_;
  const double r = config_.resolution_m;
  const int kx = m.tree.coordToKey(position_m.x()), kz = m.tree.coordToKey(position_m.z());
  const int reach = static_cast<int>(std::ceil(radius_m / r));
  KeyBox box;  // columns only, no voxel layer
  box.x_lo = kx - reach;
  box.x_hi = kx + reach;
  box.z_lo = kz - reach;
  box.z_hi = kz + reach;
  m.columns.ensure(box);
  for (int dz = -reach; dz <= reach; ++dz) {
    for (int dx = -reach; dx <= reach; ++dx) {
      const double cx = m.tree.keyToCoord(static_cast<octomap::key_type>(kx + dx));
      const double cz = m.tree.keyToCoord(static_cast<octomap::key_type>(kz + dz));
      if (std::hypot(cx - position_m.x(), cz - position_m.z()) > radius_m) continue;
      m.columns.set_footprint(m.columns.column(kx + dx, kz + dz));
    }
  }
}

OccupancyGrid2D OccupancyMap::grid(float floor_y_m) const {
  const Impl& m = *impl_;
  ColumnCache& columns = m.columns;
  columns.refresh(m.band(floor_y_m, config_), m.tree.getOccupancyThresLog());
  const std::vector<Cell>& state = columns.states();
  const int cols = columns.cols(), rows = columns.rows();

  // the known extent in cache cells
  int c_lo = cols, c_hi = -1, r_lo = rows, r_hi = -1;
  for (int row = 0; row < rows; ++row) {
    for (int col = 0; col < cols; ++col) {
      if (state[static_cast<size_t>(row) * cols + col] == Cell::unexplored) continue;
      c_lo = std::min(c_lo, col);
      c_hi = std::max(c_hi, col);
      r_lo = std::min(r_lo, row);
      r_hi = std::max(r_hi, row);
    }
  }
  const float res = static_cast<float>(config_.resolution_m);
  if (c_hi < 0) return OccupancyGrid2D(0, 0, res, 0.0f, 0.0f);

  // copy it out with the margin; cell (0, 0)'s lower corner is key (kx, kz)'s
  const int margin = config_.grid_margin_cells;
  const int key_x0 = columns.x0() + c_lo - margin, key_z0 = columns.z0() + r_lo - margin;
  const auto lower_edge = [&](int key) {
    return static_cast<float>(m.tree.keyToCoord(static_cast<octomap::key_type>(key)) - 0.5 * config_.resolution_m);
  };
  OccupancyGrid2D out(c_hi - c_lo + 1 + 2 * margin, r_hi - r_lo + 1 + 2 * margin, res, lower_edge(key_x0),
                      lower_edge(key_z0));
  for (int row = r_lo; row <= r_hi; ++row) {
    for (int col = c_lo; col <= c_hi; ++col) {
      out.set(CellIndex{col - c_lo + margin, row - r_lo + margin}, state[static_cast<size_t>(row) * cols + col]);
    }
  }
  return out;
}

size_t OccupancyMap::leaf_count() const {
  impl_->maintain();
  return impl_->tree.getNumLeafNodes();
}

}  // namespace stegnav::mapping
