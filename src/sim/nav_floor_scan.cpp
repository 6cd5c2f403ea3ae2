#include "nav_floor_scan.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "embree_scene.hpp"
#include "stegnav/core/error.hpp"

namespace stegnav::sim {
namespace {

constexpr size_t kMaxColumns = 200'000'000;  // ~10 km^2 at 5 cm
constexpr int kMaxHitsPerColumn = 512;
constexpr float kSkipAfterHit_m = 1e-3f;     // surfaces closer than this below a hit merge
constexpr float kFacingEpsilon = 1e-3f;      // |normal.y| below this: a vertical face, neither up nor down
constexpr double kBandSpacing_m = 0.2;       // vertical spacing of the wall probes (in metres)
// off-centre nudge of the column rays (in metres), see column_sample_point
constexpr float kJitterX_m = 3.1e-5f, kJitterZ_m = 1.7e-5f;

// Unit normal from the triangle's winding (counter-clockwise = front, as in
// glTF), so "upward-facing" does not depend on the ray backend's convention.
Vec3f winding_normal(const TriangleMesh& mesh, std::uint32_t triangle) {
  const Vec3f& a = mesh.positions_m[mesh.indices[3 * triangle]];
  const Vec3f& b = mesh.positions_m[mesh.indices[3 * triangle + 1]];
  const Vec3f& c = mesh.positions_m[mesh.indices[3 * triangle + 2]];
  const Vec3f n = (b - a).cross(c - a);
  const float length = n.norm();
  return length > 0.0f ? Vec3f(n / length) : Vec3f::Zero();
}

// Standable floor heights of one column, lowest first.
void scan_column(const RayCaster& caster, const Vec3f& top_m, float depth_m, float min_up,
                 float agent_height_m, std::vector<float>* out) {
  const TriangleMesh& mesh = caster.scene().mesh;
  const Vec3f down(0.0f, -1.0f, 0.0f);
  // walk the ray down through every surface; the previous hit is the next
  // surface above the current one. When that surface faces up, the ray is
  // inside a closed solid (it entered through a top and has not left through
  // a bottom), e.g. under a wall standing on the floor slab: no floor there.
  float above_y = std::numeric_limits<float>::infinity();
  bool inside_solid = false;
  float t_near = 0.0f;
  const size_t first = out->size();
  for (int hits = 0; hits < kMaxHitsPerColumn; ++hits) {
    const RayHit hit = caster.cast(top_m, down, t_near, depth_m);
    if (!hit.hit) break;
    const float y = top_m.y() - hit.distance_m;
    const float normal_y = winding_normal(mesh, hit.triangle).y();
    if (normal_y >= min_up && !inside_solid && above_y - y >= agent_height_m) out->push_back(y);
    above_y = y;
    if (std::abs(normal_y) > kFacingEpsilon) inside_solid = normal_y > 0.0f;
    t_near = hit.distance_m + kSkipAfterHit_m;
  }
  std::reverse(out->begin() + static_cast<std::ptrdiff_t>(first), out->end());
}

}  // namespace

FloorScan make_floor_grid(const SceneAsset& scene, const NavGridConfig& config) {
  const Box3f& bounds = scene.bounds.empty() ? scene.mesh.bounds() : scene.bounds;
  const std::string& name = scene.name.empty() ? scene.mesh_path : scene.name;
  if (bounds.empty()) throw Error(cat(name, ": no navigable floor: the mesh is empty"));
  FloorScan grid;
  grid.origin_xz_m = Vec2f(bounds.min_m.x(), bounds.min_m.z());
  const Vec3f size = bounds.size_m();
  // a whole number of cells (up to float rounding) needs no extra column
  grid.size_x = std::max(1, static_cast<int>(std::ceil(size.x() / config.cell_size_m - 1e-4)));
  grid.size_z = std::max(1, static_cast<int>(std::ceil(size.z() / config.cell_size_m - 1e-4)));
  const size_t columns = static_cast<size_t>(grid.size_x) * grid.size_z;
  if (columns > kMaxColumns) {
    throw Error(cat(name, ": nav grid of ", grid.size_x, " x ", grid.size_z, " cells of ", config.cell_size_m,
                    " m is too large (more than ", kMaxColumns, " columns)"));
  }
  return grid;
}

Vec3f column_sample_point(const FloorScan& grid, const NavGridConfig& config, int x, int z, float y_m) {
  return Vec3f(static_cast<float>(grid.origin_xz_m.x() + (x + 0.5) * config.cell_size_m) + kJitterX_m, y_m,
               static_cast<float>(grid.origin_xz_m.y() + (z + 0.5) * config.cell_size_m) + kJitterZ_m);
}

void scan_floors(const RayCaster& caster, const NavGridConfig& config, FloorScan* grid) {
  const Box3f& bounds = caster.scene().bounds.empty() ? caster.scene().mesh.bounds() : caster.scene().bounds;
  const float top_y = bounds.max_m.y() + 1.0f;
  const float depth_m = bounds.size_m().y() + 2.0f;
  const float min_up = static_cast<float>(std::cos(deg_to_rad(config.max_slope_deg)));
  const float agent_height_m = static_cast<float>(config.agent_height_m);

  // rows in parallel, each into its own buffers; joined in row order below
  std::vector<std::vector<float>> row_heights(grid->size_z);
  std::vector<std::vector<std::int32_t>> row_counts(grid->size_z);
  tbb::parallel_for(tbb::blocked_range<int>(0, grid->size_z), [&](const tbb::blocked_range<int>& rows) {
    set_ftz_daz();
    for (int z = rows.begin(); z != rows.end(); ++z) {
      row_counts[z].resize(grid->size_x);
      for (int x = 0; x < grid->size_x; ++x) {
        const size_t before = row_heights[z].size();
        scan_column(caster, column_sample_point(*grid, config, x, z, top_y), depth_m, min_up, agent_height_m,
                    &row_heights[z]);
        row_counts[z][x] = static_cast<std::int32_t>(row_heights[z].size() - before);
      }
    }
  });

  grid->column_first.assign(static_cast<size_t>(grid->size_x) * grid->size_z + 1, 0);
  grid->heights_m.clear();
  size_t c = 0;
  for (int z = 0; z < grid->size_z; ++z) {
    grid->heights_m.insert(grid->heights_m.end(), row_heights[z].begin(), row_heights[z].end());
    for (int x = 0; x < grid->size_x; ++x, ++c) {
      grid->column_first[c + 1] = grid->column_first[c] + row_counts[z][x];
    }
  }
  STEGNAV_CHECK(grid->column_first.back() == static_cast<std::int32_t>(grid->heights_m.size()),
                "floor scan count mismatch");
}

bool cylinder_clear(const RayCaster& caster, const NavGridConfig& config, const Vec3f& foot_m) {
  if (config.agent_radius_m <= 0.0) return true;
  // four diameters (8 directions): each ray crosses the disk from rim to rim
  static const float kDiagonal = static_cast<float>(std::sqrt(0.5));
  static const Vec3f kDiameters[4] = {{1, 0, 0}, {0, 0, 1}, {kDiagonal, 0, kDiagonal}, {kDiagonal, 0, -kDiagonal}};
  const double band_m = config.agent_height_m - config.max_climb_m;
  const int levels = std::max(1, static_cast<int>(std::ceil(band_m / kBandSpacing_m)));
  const float radius_m = static_cast<float>(config.agent_radius_m);
  // heights at the middles of `levels` equal slices of the band
  for (int level = 0; level < levels; ++level) {
    const double y = foot_m.y() + config.max_climb_m + band_m * (level + 0.5) / levels;
    const Vec3f centre(foot_m.x(), static_cast<float>(y), foot_m.z());
    for (const Vec3f& direction : kDiameters) {
      if (caster.occluded(centre - radius_m * direction, direction, 0.0f, 2.0f * radius_m)) return false;
    }
  }
  return true;
}

}  // namespace stegnav::sim
