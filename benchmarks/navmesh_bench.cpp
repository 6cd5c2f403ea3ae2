// The navmesh (Recast/Detour) beside the old navigable grid, on the same
// scenes in one run (docs/navigation.md, benchmarks/README.md "Navigation"):
// per scene the bake time of each, their memory, and per query the time of
//   point to point:  1000 seeded pairs of navmesh points, one geodesic each;
//   to 30 goals:     200 seeded starts, the nearest of 30 seeded points;
// and how far the two distances lie apart where both answer.
//   navmesh_bench SCENE.glb [SCENE.glb ...]
// Builds timed by the wall clock (the grid's build uses every core, the bake
// one), queries by this thread's CPU time (the machine is shared). Prints a Markdown
// row a scene and one JSON line a scene on stderr.
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "stegnav/sim/geodesic.hpp"
#include "stegnav/sim/nav_grid.hpp"
#include "stegnav/sim/navmesh.hpp"
#include "stegnav/sim/ray_caster.hpp"
#include "stegnav/sim/scene_loader.hpp"

namespace {

using namespace stegnav;

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: navmesh_bench SCENE.glb [SCENE.glb ...]\n");
    return 2;
  }
  std::printf("| scene | triangles | navmesh bake s | grid build s | navmesh KiB | grid KiB | polygons | islands | "
              "area m² | µs point-point (mesh / grid) | µs to 30 (mesh / grid) | median abs Δ m | both answered |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (int a = 1; a < argc; ++a) {
    sim::SceneLoadOptions load;
    load.load_semantics = false;
    load.load_textures = false;
    const sim::SceneAssetPtr scene = sim::load_scene(argv[a], load);
    const auto caster = std::make_shared<const sim::RayCaster>(scene);

    // builds: wall clock (the grid's build runs on TBB threads); queries: this thread's CPU time
    auto wall = std::chrono::steady_clock::now();
    const auto navmesh = sim::NavMesh::bake(scene->mesh, sim::NavMeshSettings{}, scene->name);
    const double bake_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count();
    sim::NavGridConfig grid_config;
    grid_config.agent_radius_m = 0.1;  // the navmesh's defaults, for a like comparison
    grid_config.agent_height_m = 1.5;
    grid_config.max_climb_m = 0.2;
    wall = std::chrono::steady_clock::now();
    const sim::NavGrid grid = sim::NavGrid::build(*caster, grid_config);
    const double grid_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count();

    sim::NavMeshQuery query(navmesh);
    sim::GeodesicPlanner planner(grid);
    std::mt19937_64 random(1);
    double t = 0.0;
    std::vector<std::pair<Vec3f, Vec3f>> pairs;
    for (int i = 0; i < 1000; ++i) pairs.emplace_back(*query.random_point(&random), *query.random_point(&random));
    std::vector<double> mesh_d(pairs.size(), NAN), grid_d(pairs.size(), NAN);
    t = cpu_seconds();
    for (size_t i = 0; i < pairs.size(); ++i) {
      if (const auto d = query.distance(pairs[i].first, pairs[i].second)) mesh_d[i] = *d;
    }
    const double mesh_pp_us = 1e6 * (cpu_seconds() - t) / static_cast<double>(pairs.size());
    t = cpu_seconds();
    for (size_t i = 0; i < pairs.size(); ++i) {
      if (const auto d = planner.distance(pairs[i].first, pairs[i].second)) grid_d[i] = *d;
    }
    const double grid_pp_us = 1e6 * (cpu_seconds() - t) / static_cast<double>(pairs.size());
    std::vector<double> delta;
    for (size_t i = 0; i < pairs.size(); ++i) {
      if (std::isfinite(mesh_d[i]) && std::isfinite(grid_d[i])) delta.push_back(std::abs(mesh_d[i] - grid_d[i]));
    }

    std::vector<Vec3f> goals;
    for (int i = 0; i < 30; ++i) goals.push_back(*query.random_point(&random));
    std::vector<Vec3f> starts;
    for (int i = 0; i < 200; ++i) starts.push_back(*query.random_point(&random));
    t = cpu_seconds();
    for (const Vec3f& s : starts) query.distance_to_nearest(s, goals);
    const double mesh_multi_us = 1e6 * (cpu_seconds() - t) / static_cast<double>(starts.size());
    t = cpu_seconds();
    for (const Vec3f& s : starts) planner.distance_to_nearest(s, goals);
    const double grid_multi_us = 1e6 * (cpu_seconds() - t) / static_cast<double>(starts.size());

    const double mesh_kib = static_cast<double>(navmesh->data_bytes()) / 1024.0;
    const double grid_kib = static_cast<double>(grid.node_count() * (4 + 4 + 1 + 4) +
                                                (static_cast<size_t>(grid.columns_x()) * grid.columns_z() + 1) * 4) /
                            1024.0;
    std::printf("| %s | %zu | %.3f | %.3f | %.0f | %.0f | %zu | %zu | %.1f | %.1f / %.1f | %.1f / %.1f | %.3f | %zu |\n",
                scene->name.c_str(), scene->mesh.triangle_count(), bake_s, grid_s, mesh_kib, grid_kib,
                navmesh->polygon_count(), navmesh->islands().size(), navmesh->navigable_area_m2(), mesh_pp_us,
                grid_pp_us, mesh_multi_us, grid_multi_us, median(delta), delta.size());
    const nlohmann::json line = {{"scene", scene->name},          {"triangles", scene->mesh.triangle_count()},
                                 {"navmesh_bake_s", bake_s},       {"grid_build_s", grid_s},
                                 {"navmesh_kib", mesh_kib},        {"grid_kib", grid_kib},
                                 {"polygons", navmesh->polygon_count()}, {"islands", navmesh->islands().size()},
                                 {"area_m2", navmesh->navigable_area_m2()}, {"point_point_us", {mesh_pp_us, grid_pp_us}},
                                 {"to_30_us", {mesh_multi_us, grid_multi_us}}, {"median_abs_delta_m", median(delta)},
                                 {"both_answered", delta.size()}};
    std::fprintf(stderr, "%s\n", line.dump().c_str());
  }
  return 0;
}
