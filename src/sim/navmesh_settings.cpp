#include <cmath>

#include "stegnav/core/error.hpp"
#include "stegnav/sim/navmesh.hpp"

namespace stegnav::sim {
namespace {

void require_setting(bool ok, const char* field, double value, const char* range) {
  if (!ok) throw Error(cat("navmesh.", field, " = ", value, ": must be in ", range));
}

}  // namespace

void NavMeshSettings::validate() const {
  require_setting(cell_size_m > 0.0 && cell_size_m <= 1.0, "cell_size_m", cell_size_m, "(0, 1]");
  require_setting(cell_height_m > 0.0 && cell_height_m <= 1.0, "cell_height_m", cell_height_m, "(0, 1]");
  require_setting(agent_height_m > 0.0 && agent_height_m <= 10.0, "agent_height_m", agent_height_m, "(0, 10]");
  require_setting(agent_radius_m >= 0.0 && agent_radius_m <= 5.0, "agent_radius_m", agent_radius_m, "[0, 5]");
  require_setting(agent_max_climb_m >= 0.0 && agent_max_climb_m <= 5.0, "agent_max_climb_m", agent_max_climb_m,
                  "[0, 5]");
  require_setting(agent_max_slope_deg >= 0.0 && agent_max_slope_deg < 90.0, "agent_max_slope_deg",
                  agent_max_slope_deg, "[0, 90)");
  require_setting(region_min_size >= 0.0 && region_min_size <= 1000.0, "region_min_size", region_min_size,
                  "[0, 1000]");
  require_setting(region_merge_size >= 0.0 && region_merge_size <= 1000.0, "region_merge_size", region_merge_size,
                  "[0, 1000]");
  require_setting(edge_max_len_m >= 0.0 && edge_max_len_m <= 100.0, "edge_max_len_m", edge_max_len_m, "[0, 100]");
  require_setting(edge_max_error >= 0.0 && edge_max_error <= 100.0, "edge_max_error", edge_max_error, "[0, 100]");
  // Detour polygons have at most DT_VERTS_PER_POLYGON = 6 corners
  require_setting(verts_per_poly >= 3.0 && verts_per_poly <= 6.0, "verts_per_poly", verts_per_poly, "[3, 6]");
  require_setting(detail_sample_dist >= 0.0 && detail_sample_dist <= 100.0, "detail_sample_dist", detail_sample_dist,
                  "[0, 100]");
  require_setting(detail_sample_max_error >= 0.0 && detail_sample_max_error <= 100.0, "detail_sample_max_error",
                  detail_sample_max_error, "[0, 100]");
}

bool NavMeshSettings::operator==(const NavMeshSettings& o) const {
  // habitat-sim compares within 1e-5 (its operator== also forgets
  // regionMergeSize; this one does not)
  const auto close = [](double a, double b) { return std::abs(a - b) < 1e-5; };
  return close(cell_size_m, o.cell_size_m) && close(cell_height_m, o.cell_height_m) &&
         close(agent_height_m, o.agent_height_m) && close(agent_radius_m, o.agent_radius_m) &&
         close(agent_max_climb_m, o.agent_max_climb_m) && close(agent_max_slope_deg, o.agent_max_slope_deg) &&
         close(region_min_size, o.region_min_size) && close(region_merge_size, o.region_merge_size) &&
         close(edge_max_len_m, o.edge_max_len_m) && close(edge_max_error, o.edge_max_error) &&
         close(verts_per_poly, o.verts_per_poly) && close(detail_sample_dist, o.detail_sample_dist) &&
         close(detail_sample_max_error, o.detail_sample_max_error) &&
         filter_low_hanging_obstacles == o.filter_low_hanging_obstacles &&
         filter_ledge_spans == o.filter_ledge_spans &&
         filter_walkable_low_height_spans == o.filter_walkable_low_height_spans;
}

NavMeshSettings goat_navmesh_settings() {
  NavMeshSettings settings;
  settings.agent_radius_m = 0.17;
  settings.agent_height_m = 1.41;
  settings.agent_max_climb_m = 0.1;
  settings.cell_height_m = 0.05;
  return settings;
}

}  // namespace stegnav::sim
