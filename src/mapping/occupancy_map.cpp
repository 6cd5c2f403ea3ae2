#include "stegnav/mapping/occupancy_map.hpp"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace stegnav::mapping {
namespace {

constexpr std::uint8_t kDirty = 1;      // column touched since the last grid()
constexpr std::uint8_t kFootprint = 2;  // the body stood on the column

// The voxel layers of the height band above one floor (octree y keys).
struct Band {
  int floor_lo = 0;     // lowest floor-layer key (the voxel holding floor_y - r)
  int obstacle_lo = 0;  // lowest obstacle key (the voxel holding floor_y + min_obstacle_height)
  int top = 0;          // highest obstacle key (the voxel holding floor_y + agent_height)
  bool operator==(const Band& o) const {
    return floor_lo == o.floor_lo && obstacle_lo == o.obstacle_lo && top == o.top;
  }
  bool operator!=(const Band& o) const { return !(*this == o); }
};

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
  // scratch reused between frames
  octomap::KeySet free_keys, occupied_keys, free_ends;
  octomap::KeyRay key_ray;
  // the 2D column cache over octree keys [kx0, kx0 + cols) x [kz0, kz0 + rows)
  mutable int kx0 = 0, kz0 = 0, cols = 0, rows = 0;
  mutable std::vector<Cell> state;
  mutable std::vector<std::uint8_t> flags;
  mutable std::vector<std::int32_t> dirty;  // cache indices with kDirty set
  mutable Band cached_band{0, 0, -1};

  Band band(float floor_y_m, const OccupancyMapConfig& c) const {
    const double r = c.resolution_m;
    return Band{tree.coordToKey(floor_y_m - r), tree.coordToKey(floor_y_m + c.min_obstacle_height_m),
                tree.coordToKey(floor_y_m + c.agent_height_m)};
  }

  // Grows the cache to hold the key box [x_lo, x_hi] x [z_lo, z_hi].
  void ensure(int x_lo, int x_hi, int z_lo, int z_hi) const {
    if (cols > 0 && x_lo >= kx0 && z_lo >= kz0 && x_hi < kx0 + cols && z_hi < kz0 + rows) return;
    constexpr int kSlack = 32;  // cells added on a side that grows, so growth is rare
    const int nx0 = cols > 0 ? std::min(kx0, x_lo - kSlack) : x_lo - kSlack;
    const int nz0 = rows > 0 ? std::min(kz0, z_lo - kSlack) : z_lo - kSlack;
    const int nx1 = cols > 0 ? std::max(kx0 + cols, x_hi + 1 + kSlack) : x_hi + 1 + kSlack;
    const int nz1 = rows > 0 ? std::max(kz0 + rows, z_hi + 1 + kSlack) : z_hi + 1 + kSlack;
    std::vector<Cell> new_state(static_cast<size_t>(nx1 - nx0) * (nz1 - nz0), Cell::unexplored);
    std::vector<std::uint8_t> new_flags(new_state.size(), 0);
    dirty.clear();
    for (int z = 0; z < rows; ++z) {
      for (int x = 0; x < cols; ++x) {
        const size_t from = static_cast<size_t>(z) * cols + x;
        const size_t to = static_cast<size_t>(z + kz0 - nz0) * (nx1 - nx0) + (x + kx0 - nx0);
        new_state[to] = state[from];
        new_flags[to] = flags[from];
        if (new_flags[to] & kDirty) dirty.push_back(static_cast<std::int32_t>(to));
      }
    }
    kx0 = nx0;
    kz0 = nz0;
    cols = nx1 - nx0;
    rows = nz1 - nz0;
    state.swap(new_state);
    flags.swap(new_flags);
  }

  void touch(int kx, int kz) const {
    const size_t i = static_cast<size_t>(kz - kz0) * cols + (kx - kx0);
    if (flags[i] & kDirty) return;
    flags[i] |= kDirty;
    dirty.push_back(static_cast<std::int32_t>(i));
  }

  // The 2D state of one column for `b` (see the header).
  Cell column_state(int kx, int kz, std::uint8_t column_flags, const Band& b) const {
    bool known = false;
    for (int ky = b.floor_lo; ky <= b.top; ++ky) {
      const octomap::OcTreeNode* node =
          tree.search(octomap::OcTreeKey(static_cast<octomap::key_type>(kx), static_cast<octomap::key_type>(ky),
                                         static_cast<octomap::key_type>(kz)));
      if (node == nullptr) continue;
      if (ky >= b.obstacle_lo && tree.isNodeOccupied(node)) return Cell::occupied;
      known = true;
    }
    return known || (column_flags & kFootprint) ? Cell::free : Cell::unexplored;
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
  fields.read("resolution_m", &c.resolution_m);
  fields.read("max_range_m", &c.max_range_m);
  fields.read("pixel_stride", &c.pixel_stride);
  fields.read("min_obstacle_height_m", &c.min_obstacle_height_m);
  fields.read("agent_height_m", &c.agent_height_m);
  fields.read("grid_margin_cells", &c.grid_margin_cells);
  fields.read("hit_probability", &c.hit_probability);
  fields.read("miss_probability", &c.miss_probability);
  fields.finish();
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

  // rays of the sampled pixels: one ray per endpoint voxel
  m.free_keys.clear();
  m.occupied_keys.clear();
  m.free_ends.clear();
  for (int y = stride / 2; y < depth.height(); y += stride) {
    for (int x = stride / 2; x < depth.width(); x += stride) {
      const float d = depth.at(x, y);
      if (!(d > 0.0f) || !std::isfinite(d)) continue;
      ++stats.pixels_used;
      const Vec3f p_camera = camera.ray_camera(x, y) * d;
      const float range = p_camera.norm();
      const bool hit = range <= max_range;
      const Vec3f end = origin + R * (hit ? p_camera : Vec3f(p_camera * (max_range / range)));
      float t0 = 0.0f, t1 = 1.0f;
      if (!clip_to_slab(origin, end, y_lo, y_hi, &t0, &t1)) continue;
      const Vec3f a = origin + t0 * (end - origin), b = origin + t1 * (end - origin);
      const bool ends_inside = hit && end.y() >= y_lo && end.y() <= y_hi;
      octomap::OcTreeKey end_key;
      if (!m.tree.coordToKeyChecked(to_octomap(b), end_key)) continue;
      octomap::KeySet& ends = ends_inside ? m.occupied_keys : m.free_ends;
      if (!ends.insert(end_key).second) continue;  // a ray to this voxel is cast already
      ++stats.rays_cast;
      if (m.tree.computeRayKeys(to_octomap(a), to_octomap(b), m.key_ray)) {
        m.free_keys.insert(m.key_ray.begin(), m.key_ray.end());
      }
    }
  }

  // grow the column cache over every key about to change
  int x_lo = std::numeric_limits<int>::max(), x_hi = std::numeric_limits<int>::min();
  int z_lo = x_lo, z_hi = x_hi;
  const auto extend = [&](const octomap::KeySet& keys) {
    for (const octomap::OcTreeKey& k : keys) {
      x_lo = std::min<int>(x_lo, k[0]);
      x_hi = std::max<int>(x_hi, k[0]);
      z_lo = std::min<int>(z_lo, k[2]);
      z_hi = std::max<int>(z_hi, k[2]);
    }
  };
  extend(m.free_keys);
  extend(m.occupied_keys);
  if (x_lo > x_hi) return stats;
  m.ensure(x_lo, x_hi, z_lo, z_hi);

  // octree updates: free along the rays, occupied at the ends (a voxel both
  // crossed and hit in this frame counts as hit)
  for (const octomap::OcTreeKey& k : m.free_keys) {
    if (m.occupied_keys.count(k) != 0) continue;
    m.tree.updateNode(k, false);
    m.touch(k[0], k[2]);
    ++stats.free_updates;
  }
  for (const octomap::OcTreeKey& k : m.occupied_keys) {
    m.tree.updateNode(k, true);
    m.touch(k[0], k[2]);
    ++stats.occupied_updates;
  }
  return stats;
}

void OccupancyMap::mark_footprint(const Vec3f& position_m, float radius_m) {
  Impl& m = *impl_;
  const double r = config_.resolution_m;
  const int kx = m.tree.coordToKey(position_m.x()), kz = m.tree.coordToKey(position_m.z());
  const int reach = static_cast<int>(std::ceil(radius_m / r));
  m.ensure(kx - reach, kx + reach, kz - reach, kz + reach);
  for (int dz = -reach; dz <= reach; ++dz) {
    for (int dx = -reach; dx <= reach; ++dx) {
      const double cx = m.tree.keyToCoord(static_cast<octomap::key_type>(kx + dx));
      const double cz = m.tree.keyToCoord(static_cast<octomap::key_type>(kz + dz));
      if (std::hypot(cx - position_m.x(), cz - position_m.z()) > radius_m) continue;
      const size_t i = static_cast<size_t>(kz + dz - m.kz0) * m.cols + (kx + dx - m.kx0);
      m.flags[i] |= kFootprint;
      m.touch(kx + dx, kz + dz);
    }
  }
}

OccupancyGrid2D OccupancyMap::grid(float floor_y_m) const {
  const Impl& m = *impl_;
  // recompute the touched columns (all of them for another band)
  const Band band = m.band(floor_y_m, config_);
  if (band != m.cached_band) {
    m.dirty.clear();
    for (size_t i = 0; i < m.flags.size(); ++i) {
      m.flags[i] |= kDirty;
      m.dirty.push_back(static_cast<std::int32_t>(i));
    }
    m.cached_band = band;
  }
  for (const std::int32_t i : m.dirty) {
    m.state[i] = m.column_state(m.kx0 + i % m.cols, m.kz0 + i / m.cols, m.flags[i], band);
    m.flags[i] &= static_cast<std::uint8_t>(~kDirty);
  }
  m.dirty.clear();

  // the known extent in cache cells
  int c_lo = m.cols, c_hi = -1, r_lo = m.rows, r_hi = -1;
  for (int row = 0; row < m.rows; ++row) {
    for (int col = 0; col < m.cols; ++col) {
      if (m.state[static_cast<size_t>(row) * m.cols + col] == Cell::unexplored) continue;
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
  const int key_x0 = m.kx0 + c_lo - margin, key_z0 = m.kz0 + r_lo - margin;
  const auto lower_edge = [&](int key) {
    return static_cast<float>(m.tree.keyToCoord(static_cast<octomap::key_type>(key)) - 0.5 * config_.resolution_m);
  };
  OccupancyGrid2D out(c_hi - c_lo + 1 + 2 * margin, r_hi - r_lo + 1 + 2 * margin, res, lower_edge(key_x0),
                      lower_edge(key_z0));
  for (int row = r_lo; row <= r_hi; ++row) {
    for (int col = c_lo; col <= c_hi; ++col) {
      out.set(CellIndex{col - c_lo + margin, row - r_lo + margin}, m.state[static_cast<size_t>(row) * m.cols + col]);
    }
  }
  return out;
}

size_t OccupancyMap::leaf_count() const { return impl_->tree.getNumLeafNodes(); }

}  // namespace stegnav::mapping
