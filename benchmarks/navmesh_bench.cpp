// The navmesh (Recast/Detour) on real and generated scenes
// (docs/navigation.md, benchmarks/README.md "Navigation"): per scene the bake
// time with habitat-sim's defaults and with GOAT-Bench's rebake, the Detour
// data's size, and per query the time of
//   point to point:  1000 seeded pairs of navmesh points, one geodesic each;
//   to 30 goals:     200 seeded starts, the nearest of 30 seeded points;
//   a body step:     1000 seeded 0.25 m try_step calls, without sliding;
// and the 5 cm raster pictures and room checks use.
//   navmesh_bench SCENE.glb [SCENE.glb ...]
// Bakes and the raster timed by the wall clock, queries by this thread's CPU
// time (the machine is shared). Prints a Markdown row a scene and one JSON
// line a scene on stderr. (The old grid's side-by-side figures, measured
// before it was deleted, are in benchmarks/README.md.)
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "stegnav/sim/navmesh.hpp"
#include "stegnav/sim/navmesh_raster.hpp"
#include "stegnav/sim/ray_caster.hpp"
#include "stegnav/sim/scene_loader.hpp"

namespace {

using namespace stegnav;

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: navmesh_bench SCENE.glb [SCENE.glb ...]\n");
    return 2;
  }
  std::printf("| scene | triangles | bake s (defaults / GOAT) | navmesh KiB | polygons | islands | area m² | "
              "µs point–point | µs to 30 | µs try_step | raster 5 cm s |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (int a = 1; a < argc; ++a) {
    sim::SceneLoadOptions load;
    load.load_semantics = false;
    load.load_textures = false;
    const sim::SceneAssetPtr scene = sim::load_scene(argv[a], load);

    auto wall = std::chrono::steady_clock::now();
    const auto navmesh = sim::NavMesh::bake(scene->mesh, sim::NavMeshSettings{}, scene->name);
    const double bake_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count();
    wall = std::chrono::steady_clock::now();
    const auto goat = sim::NavMesh::bake(scene->mesh, sim::goat_navmesh_settings(), scene->name);
    const double goat_bake_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count();

    sim::NavMeshQuery query(navmesh);
    std::mt19937_64 random(1);
    std::vector<std::pair<Vec3f, Vec3f>> pairs;
    for (int i = 0; i < 1000; ++i) pairs.emplace_back(*query.random_point(&random), *query.random_point(&random));
    double t = cpu_seconds();
    size_t answered = 0;
    for (const auto& [from, to] : pairs) answered += query.distance(from, to).has_value();
    const double pp_us = 1e6 * (cpu_seconds() - t) / static_cast<double>(pairs.size());

    std::vector<Vec3f> goals;
    for (int i = 0; i < 30; ++i) goals.push_back(*query.random_point(&random));
    std::vector<Vec3f> starts;
    for (int i = 0; i < 200; ++i) starts.push_back(*query.random_point(&random));
    t = cpu_seconds();
    for (const Vec3f& s : starts) query.distance_to_nearest(s, goals);
    const double multi_us = 1e6 * (cpu_seconds() - t) / static_cast<double>(starts.size());

    std::uniform_real_distribution<double> yaw(-180.0, 180.0);
    std::vector<std::pair<Vec3f, Vec3f>> steps;
    for (int i = 0; i < 1000; ++i) {
      const Vec3f from = *query.random_point(&random);
      steps.emplace_back(from, from + 0.25f * heading_from_yaw_deg(yaw(random)));
    }
    t = cpu_seconds();
    size_t collided = 0;
    for (const auto& [from, to] : steps) collided += query.try_step(from, to, false).collided;
    const double step_us = 1e6 * (cpu_seconds() - t) / static_cast<double>(steps.size());

    wall = std::chrono::steady_clock::now();
    const sim::NavMeshRaster raster(*navmesh, sim::NavLattice::covering(navmesh->bounds_m(), 0.05));
    const double raster_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count();

    const double kib = static_cast<double>(navmesh->data_bytes()) / 1024.0;
    std::printf("| %s | %zu | %.3f / %.3f | %.0f | %zu | %zu | %.1f | %.1f | %.1f | %.1f | %.3f |\n", scene->name.c_str(),
                scene->mesh.triangle_count(), bake_s, goat_bake_s, kib, navmesh->polygon_count(),
                navmesh->islands().size(), navmesh->navigable_area_m2(), pp_us, multi_us, step_us, raster_s);
    const nlohmann::json line = {{"scene", scene->name},
                                 {"triangles", scene->mesh.triangle_count()},
                                 {"bake_s", bake_s},
                                 {"goat_bake_s", goat_bake_s},
                                 {"goat_area_m2", goat->navigable_area_m2()},
                                 {"navmesh_kib", kib},
                                 {"polygons", navmesh->polygon_count()},
                                 {"islands", navmesh->islands().size()},
                                 {"area_m2", navmesh->navigable_area_m2()},
                                 {"point_point_us", pp_us},
                                 {"pairs_answered", answered},
                                 {"to_30_us", multi_us},
                                 {"try_step_us", step_us},
                                 {"steps_collided", collided},
                                 {"raster_s", raster_s},
                                 {"raster_samples", raster.sample_count()}};
    std::fprintf(stderr, "%s\n", line.dump().c_str());
  }
  return 0;
}
