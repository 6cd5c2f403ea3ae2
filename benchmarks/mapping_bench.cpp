// Mapping per frame, all parts (docs/mapping.md, "Mapping per frame"): the
// paper's look-around (7 views 40 degrees apart, camera 1.5 m up, pitch -30,
// HFOV 120) at random navigable poses of a scene, rendered with Embree (RGB,
// depth, instances), and per frame the agent's mapping work as
// agent::WorldModel does it:
//   per view:        SimulatedDetector::detect, SceneGraph::integrate,
//                    OccupancyMap::integrate;
//   per look-around: mark_footprint + grid(), GridPlanner, extract_frontiers,
//                    and the rooms (segment_rooms, label_rooms, assign_rooms),
//                    amortised over its 7 frames.
// Each part is timed with the thread's CPU time and with wall-clock time; the
// load average is printed before and after.
//   mapping_bench SCENE.glb [LOOK_AROUNDS] [SEED] [PRIORS.json]
// (PRIORS defaults to configs/priors/room_categories.json, run from the
// source tree.) Profiles: 256x256 at pixel stride 4 (configs/default.json),
// 1280x1280 at stride 4 (configs/paper.json) and at stride 20.
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <string>
#include <unordered_map>
#include <vector>

#include <nlohmann/json.hpp>

#include "stegnav/core/error.hpp"
#include "stegnav/core/room_priors.hpp"
#include "stegnav/mapping/frontiers.hpp"
#include "stegnav/mapping/grid_planner.hpp"
#include "stegnav/mapping/occupancy_map.hpp"
#include "stegnav/mapping/rooms.hpp"
#include "stegnav/mapping/scene_graph.hpp"
#include "stegnav/perception/simulated_detector.hpp"
#include "stegnav/sim/navmesh.hpp"
#include "stegnav/sim/renderer.hpp"
#include "stegnav/sim/scene_loader.hpp"

namespace {

using namespace stegnav;

double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

double wall_ms() {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string one, five, fifteen;
  in >> one >> five >> fifteen;
  return one + " " + five + " " + fifteen;
}

// Summed CPU and wall time of one part.
struct PartTime {
  const char* name;
  bool per_look_around;  // runs once per look-around (amortised over its frames)
  double cpu_ms = 0.0;
  double wall_ms = 0.0;
};

// Runs f, adding its time to `part`.
template <typename F>
void timed(PartTime* part, F&& f) {
  const double c0 = thread_cpu_ms(), w0 = wall_ms();
  f();
  part->cpu_ms += thread_cpu_ms() - c0;
  part->wall_ms += wall_ms() - w0;
}

struct Profile {
  int size_px;
  int pixel_stride;
  const char* source;  // which configuration uses it
};

struct Scene {
  sim::RayCasterPtr caster;
  std::vector<std::string> vocabulary;
  std::unordered_map<perception::InstanceId, std::string> categories;
  std::vector<Vec3f> poses;  // feet on the floor
};

void run(const Profile& p, const Scene& scene, const RoomPriors& priors) {
  sim::RenderConfig render_config;
  render_config.threads = 1;
  const auto renderer = sim::make_renderer(sim::RendererKind::embree, scene.caster, render_config);
  perception::SimulatedDetector detector(perception::SimulatedDetectorConfig{}, scene.vocabulary);
  mapping::SceneGraph graph;
  mapping::OccupancyMapConfig occupancy_config;
  occupancy_config.pixel_stride = p.pixel_stride;
  mapping::OccupancyMap occupancy(occupancy_config);
  const mapping::GridPlannerConfig planner_config;
  const mapping::FrontierConfig frontier_config;
  std::vector<mapping::Frontier> frontiers;

  PartTime render{"render (embree, not in total)", false};
  std::vector<PartTime> parts = {{"detect", false},      {"scene graph", false}, {"occupancy", false},
                                 {"grid()", true},       {"planner", true},      {"frontiers", true},
                                 {"rooms", true}};
  PartTime &detect = parts[0], &graph_part = parts[1], &occupancy_part = parts[2], &grid_part = parts[3],
           &planner_part = parts[4], &frontier_part = parts[5], &rooms_part = parts[6];
  sim::Frame frame;
  View view;
  view.camera.intrinsics = CameraIntrinsics{p.size_px, p.size_px, 120.0};
  size_t frames = 0, detections = 0;
  const std::string loads_before = load_average();
  for (size_t step = 0; step < scene.poses.size(); ++step) {
    const Vec3f& feet = scene.poses[step];
    const double yaw0 = 360.0 * step / scene.poses.size();
    for (int k = 0; k < 7; ++k) {
      view.camera.pose = CameraPose{feet + Vec3f(0.0f, 1.5f, 0.0f), yaw0 + 40.0 * k, -30.0};
      timed(&render, [&] { renderer->render(view.camera, &frame); });
      perception::DetectorInput input;
      input.rgb = &frame.rgb;
      input.depth = &frame.depth;
      input.instance = &frame.instance;
      input.instance_category = &scene.categories;
      input.noise = perception::NoiseKey{1, 0, static_cast<std::uint32_t>(step), static_cast<std::uint32_t>(k)};
      timed(&detect, [&] { view.detections = detector.detect(input); });
      view.rgb = std::move(frame.rgb);
      view.depth = std::move(frame.depth);
      timed(&graph_part, [&] { graph.integrate(view, static_cast<int>(step)); });
      timed(&occupancy_part, [&] { occupancy.integrate(view, feet.y()); });
      frame.rgb = std::move(view.rgb);
      frame.depth = std::move(view.depth);
      ++frames;
      detections += view.detections.size();
    }
    // the decision step's map work (WorldModel::refresh)
    mapping::OccupancyGrid2D grid;
    timed(&grid_part, [&] {
      occupancy.mark_footprint(feet, static_cast<float>(planner_config.agent_radius_m));
      grid = occupancy.grid(feet.y());
    });
    std::unique_ptr<mapping::GridPlanner> planner;
    timed(&planner_part,
          [&] { planner = std::make_unique<mapping::GridPlanner>(grid, Vec2f(feet.x(), feet.z()), planner_config); });
    timed(&frontier_part, [&] { frontiers = mapping::extract_frontiers(*planner, frontier_config, frontiers); });
    timed(&rooms_part, [&] {
      mapping::RoomMap rooms = mapping::segment_rooms(grid);
      mapping::label_rooms(graph.nodes(), priors, &rooms);
      graph.assign_rooms(rooms);
    });
  }
  const mapping::OccupancyGrid2D grid = occupancy.grid(scene.poses.back().y());

  const double n = static_cast<double>(frames), steps = static_cast<double>(scene.poses.size());
  std::printf("\n%dx%d, HFOV 120, pitch -30, pixel stride %d (%s): %zu look-arounds, %zu frames, "
              "%.2f detections a frame, %zu nodes, map %dx%d cells, %zu frontier regions\n",
              p.size_px, p.size_px, p.pixel_stride, p.source, scene.poses.size(), frames, detections / n,
              graph.nodes().size(), grid.cols(), grid.rows(), frontiers.size());
  std::printf("load average before: %s, after: %s\n", loads_before.c_str(), load_average().c_str());
  std::printf("  %-30s %14s %14s %18s\n", "part", "CPU ms/frame", "wall ms/frame", "CPU ms/look-around");
  double total_cpu = 0.0, total_wall = 0.0;
  for (const PartTime& part : parts) {
    total_cpu += part.cpu_ms;
    total_wall += part.wall_ms;
    if (part.per_look_around) {
      std::printf("  %-30s %14.3f %14.3f %18.3f\n", part.name, part.cpu_ms / n, part.wall_ms / n,
                  part.cpu_ms / steps);
    } else {
      std::printf("  %-30s %14.3f %14.3f %18s\n", part.name, part.cpu_ms / n, part.wall_ms / n, "");
    }
  }
  std::printf("  %-30s %14.3f %14.3f\n", "total mapping", total_cpu / n, total_wall / n);
  std::printf("  %-30s %14.3f %14.3f\n", render.name, render.cpu_ms / n, render.wall_ms / n);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: mapping_bench SCENE.glb [LOOK_AROUNDS] [SEED] [PRIORS.json]\n");
    return 2;
  }
  const int look_arounds = argc > 2 ? std::atoi(argv[2]) : 30;
  const unsigned seed = argc > 3 ? static_cast<unsigned>(std::atoi(argv[3])) : 1;
  const std::string priors_path = argc > 4 ? argv[4] : "configs/priors/room_categories.json";
  try {
    if (look_arounds < 1) throw Error(cat("mapping_bench: LOOK_AROUNDS = ", look_arounds, ": must be >= 1"));
    const RoomPriors priors = read_room_priors_file(priors_path);
    const sim::SceneAssetPtr asset = sim::load_scene(argv[1]);
    Scene scene;
    scene.caster = std::make_shared<const sim::RayCaster>(asset);
    for (const sim::SemanticObject& o : asset->semantics.objects()) {
      scene.categories[perception::InstanceId{o.id}] = o.category;
      scene.vocabulary.push_back(o.category);
    }
    std::sort(scene.vocabulary.begin(), scene.vocabulary.end());
    scene.vocabulary.erase(std::unique(scene.vocabulary.begin(), scene.vocabulary.end()), scene.vocabulary.end());
    if (scene.categories.empty()) throw Error(cat(argv[1], ": no semantic annotation beside the mesh"));
    // random poses on the largest island
    const auto navmesh = sim::NavMesh::bake(asset->mesh, sim::goat_navmesh_settings(), argv[1]);
    sim::NavMeshQuery query(navmesh);
    std::mt19937_64 rng(seed);
    while (static_cast<int>(scene.poses.size()) < look_arounds) {
      if (const std::optional<Vec3f> p = query.random_point(&rng, 0)) scene.poses.push_back(*p);
    }
    std::printf("%s: %zu objects, %zu categories, %d look-arounds of 7 frames, seed %u\n", argv[1],
                scene.categories.size(), scene.vocabulary.size(), look_arounds, seed);
    for (const Profile& p : {Profile{256, 4, "configs/default.json"}, Profile{1280, 4, "configs/paper.json"},
                             Profile{1280, 20, "the 256x256 sample density"}}) {
      run(p, scene, priors);
    }
  } catch (const Error& e) {
    std::fprintf(stderr, "mapping_bench: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
