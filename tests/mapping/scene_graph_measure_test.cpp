// Hidden measurements ([.]): the scene graph's nodes against the ground
// truth of generated houses, its speed, and the room segmentation of the
// houses' floor. Evaluation-side code: it reads scene_info and the instance
// buffer, which the agent never sees. Figures go to docs/mapping.md.
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "mapping/rendered_views.hpp"
#include "stegnav/mapping/rooms.hpp"
#include "stegnav/mapping/scene_graph.hpp"
#include "stegnav/scene/house_generator.hpp"
#include "sim/nav_test_scenes.hpp"

namespace stegnav::mapping {
namespace {

const std::string kMeasurePriors = std::string(STEGNAV_SOURCE_DIR) + "/configs/priors/room_categories.json";

struct Counts {
  int nodes = 0, true_positives = 0, duplicates = 0, confirmed = 0, confirmed_true = 0;
  int objects = 0, visible = 0, found = 0, found_visible = 0;
};

// greedy matching: nodes by observations (most first), each to the nearest
// unmatched object of its category whose box (grown 0.5 m) holds its centre
void match(const SceneGraph& graph, const scene::SceneInfo& info, const std::set<std::uint32_t>& visible,
           Counts* counts) {
  std::vector<const ObjectNode*> order;
  for (const ObjectNode& n : graph.nodes()) order.push_back(&n);
  std::stable_sort(order.begin(), order.end(),
                   [](const ObjectNode* a, const ObjectNode* b) { return a->observations > b->observations; });
  std::set<std::uint32_t> matched;
  for (const ObjectNode* node : order) {
    const scene::ObjectInfo* best = nullptr;
    bool any = false;
    float best_d = 1e9f;
    for (const scene::ObjectInfo& o : info.objects) {
      if (o.category != node->category) continue;
      Box3f grown = o.bounds_m;
      grown.min_m.array() -= 0.5f;
      grown.max_m.array() += 0.5f;
      const Vec3f c = node->center();
      if ((c.array() < grown.min_m.array()).any() || (c.array() > grown.max_m.array()).any()) continue;
      any = true;
      if (matched.count(o.id)) continue;
      const float d = (c - o.bounds_m.center_m()).norm();
      if (d < best_d) {
        best_d = d;
        best = &o;
      }
    }
    ++counts->nodes;
    const bool confirmed = node->observations >= 2;
    counts->confirmed += confirmed ? 1 : 0;
    if (best != nullptr) {
      matched.insert(best->id);
      ++counts->true_positives;
      counts->confirmed_true += confirmed ? 1 : 0;  // each such node holds a distinct object
    } else if (any) {
      ++counts->duplicates;
    }
  }
  counts->objects += static_cast<int>(info.objects.size());
  for (const scene::ObjectInfo& o : info.objects) {
    const bool seen = visible.count(o.id) > 0;
    counts->visible += seen ? 1 : 0;
    counts->found += matched.count(o.id) ? 1 : 0;
    counts->found_visible += seen && matched.count(o.id) ? 1 : 0;
  }
}

bool inside(const std::vector<Vec2f>& polygon, const Vec2f& p) {
  bool in = false;
  for (size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Vec2f& a = polygon[i];
    const Vec2f& b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      in = !in;
    }
  }
  return in;
}

struct RoomCounts {
  int gt_rooms = 0, segmented = 0, free_cells = 0, correct_cells = 0, typed = 0, typed_right = 0;
};

// rooms of the floor as an explored map would show it: free = standable by a
// body of radius 0 (doors at full width), on a 0.1 m grid
void measure_rooms(const sim::RayCaster& caster, const scene::SceneInfo& info, const SceneGraph& graph,
                   const RoomPriors& priors, RoomCounts* counts) {
  sim::NavMeshSettings settings = sim::goat_navmesh_settings();
  settings.agent_radius_m = 0.0;
  const auto navmesh = sim::nav_test::navmesh_of(caster, settings);
  const sim::NavMeshRaster floor(*navmesh, sim::NavLattice::covering(navmesh->bounds_m(), 0.1));
  const sim::NavLattice& lattice = floor.lattice();
  OccupancyGrid2D grid(lattice.size_x, lattice.size_z, 0.1f, lattice.origin_xz_m.x(), lattice.origin_xz_m.y());
  for (int r = 0; r < grid.rows(); ++r) {
    for (int c = 0; c < grid.cols(); ++c) {
      const auto [first, last] = floor.samples(c, r);
      const bool free = std::any_of(first, last, [](const sim::NavSample& s) { return std::abs(s.y_m) < 0.5f; });
      grid.set({c, r}, free ? Cell::free : Cell::occupied);
    }
  }
  RoomMap rooms = segment_rooms(grid);
  label_rooms(graph.nodes(), priors, &rooms);
  counts->gt_rooms += static_cast<int>(info.rooms.size());
  counts->segmented += static_cast<int>(rooms.rooms().size());
  for (const Room& room : rooms.rooms()) {
    // the true room most of its cells lie in
    std::map<int, int> votes;
    for (const CellIndex& c : room.cells) {
      int truth = -1;
      for (size_t k = 0; k < info.rooms.size(); ++k) {
        if (inside(info.rooms[k].polygon_xz, grid.center_xz(c))) truth = static_cast<int>(k);
      }
      ++votes[truth];
    }
    int majority = -1, most = -1;
    for (const auto& [truth, n] : votes) {
      if (n > most) {
        most = n;
        majority = truth;
      }
    }
    counts->free_cells += static_cast<int>(room.cells.size());
    counts->correct_cells += majority >= 0 ? most : 0;
    if (!room.type.empty()) {
      ++counts->typed;
      counts->typed_right += majority >= 0 && info.rooms[majority].type == room.type ? 1 : 0;
    }
  }
}

}  // namespace

TEST_CASE("scene graph node precision and recall on generated houses", "[.][mapping][measure]") {
  scene::GeneratorConfig config;
  config.plan.min_rooms = 3;
  config.plan.max_rooms = 5;
  config.plan.max_area_m2 = 90;
  const scene::FurnitureCatalog catalog = scene::make_generator_catalog(config);
  const RoomPriors priors = read_room_priors_file(kMeasurePriors);
  Counts counts;
  RoomCounts room_counts;
  double integrate_s = 0.0;
  int views = 0, detections = 0;
  const int houses = 4;
  for (int h = 0; h < houses; ++h) {
    const scene::GeneratedHouse house = scene::generate_house(300 + h, config, catalog);
    const sim::SceneAssetPtr asset = sim::make_scene_asset(house.name, house.house.mesh, house.house.triangle_instance,
                                                           house.house.semantics);
    test::ViewRenderer renderer(asset, perception::SimulatedDetectorConfig{});
    const auto navmesh = sim::nav_test::navmesh_of(renderer.caster(), sim::goat_navmesh_settings());
    SceneGraph graph;
    std::set<std::uint32_t> visible;
    const std::vector<Vec3f> poses = sim::nav_test::spread_points(*navmesh, 1.5f);
    // the paper's look-around: 7 headings 40 degrees apart, camera 1.5 m up, pitched -30, HFOV 120
    for (size_t step = 0; step < poses.size(); ++step) {
      for (int k = 0; k < 7; ++k) {
        Camera camera;
        camera.intrinsics.width_px = camera.intrinsics.height_px = 256;
        camera.intrinsics.hfov_deg = 120.0;
        camera.pose.position_m = poses[step] + Vec3f(0.0f, 1.5f, 0.0f);
        camera.pose.yaw_deg = 40.0 * k + 17.0 * step;
        camera.pose.pitch_deg = -30.0;
        const View view = renderer.view(camera, perception::NoiseKey{1, static_cast<std::uint64_t>(h),
                                                                     static_cast<std::uint32_t>(step),
                                                                     static_cast<std::uint32_t>(k)});
        // ground truth: instances with at least 100 pixels within depth range
        std::map<std::uint32_t, int> pixels;
        const sim::Frame& frame = renderer.frame();
        for (size_t i = 0; i < frame.instance.pixel_count(); ++i) {
          if (frame.depth.data()[i] > 0.0f && frame.depth.data()[i] <= 6.0f) ++pixels[frame.instance.data()[i]];
        }
        for (const auto& [id, n] : pixels) {
          if (n >= 100) visible.insert(id);
        }
        const auto t0 = std::chrono::steady_clock::now();
        graph.integrate(view, static_cast<int>(step));
        integrate_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        ++views;
        detections += static_cast<int>(view.detections.size());
      }
    }
    graph.merge_duplicates();
    match(graph, house.info, visible, &counts);
    measure_rooms(renderer.caster(), house.info, graph, priors, &room_counts);
    std::printf("house %s: %zu poses, %zu nodes, %zu objects\n", house.name.c_str(), poses.size(),
                graph.nodes().size(), house.info.objects.size());
  }
  const double precision = static_cast<double>(counts.true_positives) / counts.nodes;
  const double recall = static_cast<double>(counts.found) / counts.objects;
  const double recall_visible = static_cast<double>(counts.found_visible) / counts.visible;
  const double ms_per_view = 1000.0 * integrate_s / views;
  std::printf("views %d, detections %d, nodes %d, true positives %d, duplicates %d\n", views, detections,
              counts.nodes, counts.true_positives, counts.duplicates);
  std::printf("precision %.3f, precision of nodes seen twice or more %.3f (%d nodes), their recall %.3f\n",
              precision, static_cast<double>(counts.confirmed_true) / counts.confirmed, counts.confirmed,
              static_cast<double>(counts.confirmed_true) / counts.objects);
  std::printf("recall %.3f of %d objects, %.3f of %d visible (>= 100 px within 6 m in some view)\n", recall,
              counts.objects, recall_visible, counts.visible);
  std::printf("duplicates per matched object %.3f\n", static_cast<double>(counts.duplicates) / counts.true_positives);
  std::printf("SceneGraph::integrate %.3f ms per 256x256 view (%.2f detections a view)\n", ms_per_view,
              static_cast<double>(detections) / views);
  std::printf("rooms: %d true, %d segmented, %.3f of free cells in their majority room, %d typed, %d right\n",
              room_counts.gt_rooms, room_counts.segmented,
              static_cast<double>(room_counts.correct_cells) / room_counts.free_cells, room_counts.typed,
              room_counts.typed_right);
  CHECK(precision > 0.5);
  CHECK(recall_visible > 0.5);
  CHECK(ms_per_view < 5.0);
}

}  // namespace stegnav::mapping
