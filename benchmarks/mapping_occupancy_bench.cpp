// Cost of the agent's occupancy mapping on a real scene (docs/mapping.md):
// look-arounds (7 headings 40 degrees apart, as the paper's high-level step)
// at random navigable poses, rendered with Embree; times OccupancyMap::integrate
// per frame for several image sizes and pixel strides, grid() per
// look-around, and the planner + frontier extraction on the final map.
//   mapping_occupancy_bench SCENE.glb [POSES] [SEED]
// Times are the thread's CPU time (a shared machine inflates wall-clock).
#include <time.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

#include "stegnav/core/error.hpp"
#include "stegnav/mapping/frontiers.hpp"
#include "stegnav/mapping/occupancy_map.hpp"
#include "stegnav/sim/navmesh.hpp"
#include "stegnav/sim/renderer.hpp"
#include "stegnav/sim/scene_loader.hpp"

namespace {

using namespace stegnav;

double cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

struct Profile {
  const char* name;
  int size_px;
  double hfov_deg;
  double pitch_deg;
  int stride;
};

// One run: the look-arounds of `poses`, timed; prints one line.
mapping::OccupancyGrid2D run(const Profile& p, const std::vector<Vec3f>& poses, sim::Renderer* renderer) {
  mapping::OccupancyMapConfig config;
  config.pixel_stride = p.stride;
  mapping::OccupancyMap map(config);
  sim::Frame frame;
  View view;
  view.camera.intrinsics = CameraIntrinsics{p.size_px, p.size_px, p.hfov_deg};
  double integrate_ms = 0.0, grid_ms = 0.0;
  size_t frames = 0, rays = 0, updates = 0, unchanged = 0;
  for (size_t i = 0; i < poses.size(); ++i) {
    const double yaw0 = 360.0 * i / poses.size();
    for (int k = 0; k < 7; ++k) {
      view.camera.pose = CameraPose{poses[i] + Vec3f(0.0f, 1.5f, 0.0f), yaw0 + 40.0 * k, p.pitch_deg};
      renderer->render(view.camera, &frame);
      view.depth = std::move(frame.depth);
      const double t0 = cpu_ms();
      const mapping::IntegrateStats s = map.integrate(view, poses[i].y());
      integrate_ms += cpu_ms() - t0;
      frame.depth = std::move(view.depth);
      ++frames;
      rays += s.rays_cast;
      updates += s.free_updates + s.occupied_updates;
      unchanged += s.unchanged_updates;
    }
    const double t1 = cpu_ms();
    map.mark_footprint(poses[i], 0.18f);
    map.grid(poses[i].y());
    grid_ms += cpu_ms() - t1;
  }
  const mapping::OccupancyGrid2D grid = map.grid(poses.back().y());
  std::printf("%-10s %5dpx stride %2d: integrate %6.3f ms/frame (%5zu rays, %6zu voxel updates a frame, %5zu unchanged), "
              "grid() %6.3f ms/look-around; map %dx%d cells, %zu leaves\n",
              p.name, p.size_px, p.stride, integrate_ms / frames, rays / frames, updates / frames, unchanged / frames,
              grid_ms / poses.size(), grid.cols(), grid.rows(), map.leaf_count());
  return grid;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: mapping_occupancy_bench SCENE.glb [POSES] [SEED]\n");
    return 2;
  }
  const int pose_count = argc > 2 ? std::atoi(argv[2]) : 30;
  const unsigned seed = argc > 3 ? static_cast<unsigned>(std::atoi(argv[3])) : 1;
  try {
    sim::SceneLoadOptions options;
    options.load_semantics = false;
    const auto caster = std::make_shared<const sim::RayCaster>(sim::load_scene(argv[1], options));
    const auto navmesh = sim::NavMesh::bake(caster->scene().mesh, sim::goat_navmesh_settings(), argv[1]);
    // random poses on the largest island
    sim::NavMeshQuery query(navmesh);
    std::mt19937_64 rng(seed);
    std::vector<Vec3f> poses;
    while (static_cast<int>(poses.size()) < pose_count) {
      if (const std::optional<Vec3f> p = query.random_point(&rng, 0)) poses.push_back(*p);
    }
    sim::RenderConfig render;
    render.threads = 1;
    const auto renderer = sim::make_renderer(sim::RendererKind::embree_raw_depth, caster, render);
    std::printf("%s: %d look-arounds of 7 frames\n", argv[1], pose_count);

    // GOAT-style 256x256 at several strides, then the paper's 1280x1280 profile
    mapping::OccupancyGrid2D grid;
    for (const int stride : {2, 4, 8}) run(Profile{"goat", 256, 90.0, 0.0, stride}, poses, renderer.get());
    run(Profile{"goat-tilt", 256, 90.0, -30.0, 4}, poses, renderer.get());
    for (const int stride : {10, 20, 40}) run(Profile{"paper", 1280, 120.0, -30.0, stride}, poses, renderer.get());

    // the decision-step work on a partly explored map: the first 5 look-arounds
    const std::vector<Vec3f> first(poses.begin(), poses.begin() + std::min<size_t>(5, poses.size()));
    grid = run(Profile{"goat-5", 256, 90.0, 0.0, 4}, first, renderer.get());
    poses = first;
    const Vec2f agent(poses.back().x(), poses.back().z());
    const int repeats = 20;
    double plan_ms = 0.0, frontier_ms = 0.0;
    size_t frontier_count = 0;
    for (int r = 0; r < repeats; ++r) {
      const double t0 = cpu_ms();
      const mapping::GridPlanner planner(grid, agent);
      const double t1 = cpu_ms();
      frontier_count = mapping::extract_frontiers(planner, mapping::FrontierConfig{}).size();
      frontier_ms += cpu_ms() - t1;
      plan_ms += t1 - t0;
    }
    std::printf("decision step on a %dx%d map: planner %.3f ms, frontiers %.3f ms (%zu regions)\n", grid.cols(),
                grid.rows(), plan_ms / repeats, frontier_ms / repeats, frontier_count);
  } catch (const Error& e) {
    std::fprintf(stderr, "mapping_occupancy_bench: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
