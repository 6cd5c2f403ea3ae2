// Houses generated end to end: retries, reachability, and what the simulator sees.
#include "stegnav/scene/house_generator.hpp"

#include <catch2/catch.hpp>

#include <cctype>
#include <filesystem>
#include <limits>
#include <set>

#include <nlohmann/json.hpp>

#include "stegnav/core/error.hpp"
#include "stegnav/scene/hm3d_writer.hpp"
#include "stegnav/sim/navmesh_raster.hpp"
#include "stegnav/sim/renderer.hpp"
#include "stegnav/sim/scene_loader.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"
#include "support/scene_files.hpp"

namespace stegnav::test {
namespace {

// One storey of `count` rooms.
scene::GeneratorConfig rooms(int count) {
  scene::GeneratorConfig config;
  config.plan.min_rooms = config.plan.max_rooms = count;
  config.plan.storey_weights = {1.0f};
  return config;
}

// The point of the navmesh's largest island (on a 5 cm lattice) nearest the
// room's centre; nullopt when the room has none.
std::optional<Vec3f> room_point(const sim::NavMesh& navmesh, const scene::Room& room) {
  const Vec2f c = room.rect.center();
  std::optional<Vec3f> best;
  float best_d = std::numeric_limits<float>::infinity();
  const sim::NavMeshRaster raster(navmesh, sim::NavLattice::covering(navmesh.bounds_m(), 0.05));
  raster.for_each([&](int i, int j, const sim::NavSample& sample) {
    const Vec3f p = raster.position_m(i, j, sample);
    if (sample.island != 0 || !room.rect.contains(Vec2f(p.x(), p.z()), 0.05f)) return;
    const float d = (Vec2f(p.x(), p.z()) - c).norm();
    if (d < best_d) best_d = d, best = p;
  });
  return best;
}

}  // namespace

TEST_CASE("house generator: HM3D-style scene names from the seed", "[house]") {
  const std::string name = scene::scene_name(42);
  REQUIRE(name.size() == 14);
  CHECK(name.substr(0, 6) == "00042-");
  for (char c : name.substr(6)) CHECK(std::isalpha(static_cast<unsigned char>(c)));
  CHECK(scene::scene_name(42) == name);
  CHECK(scene::scene_name(123456).substr(0, 6) == "23456-");
  std::set<std::string> names;
  for (std::uint64_t seed = 0; seed < 200; ++seed) names.insert(scene::scene_name(seed).substr(6));
  CHECK(names.size() == 200);
}

TEST_CASE("house generator: retries count their failures and keep the first valid layout", "[house]") {
  for (std::uint64_t seed : {0, 1, 2, 3}) {
    const scene::GeneratedHouse h = scene::generate_house(seed, rooms(6), primitive_catalog());
    INFO("seed " << seed);
    CHECK(h.seed == seed);
    CHECK(h.name == scene::scene_name(seed));
    CHECK(h.attempts >= 1);
    CHECK(h.sub_seed == seed * 1000 + static_cast<std::uint64_t>(h.attempts - 1));
    CHECK(h.failure_details.size() == static_cast<size_t>(h.attempts - 1));
    int counted = 0;
    for (const auto& [reason, count] : h.failures_by_reason) counted += count;
    CHECK(counted >= h.attempts - 1);
    CHECK(h.validation.ok());
    CHECK(h.layout.plan.rooms.size() == 6);
    CHECK(h.info.objects.size() == h.layout.objects.size());
    // the same seed: the same house
    const scene::GeneratedHouse again = scene::generate_house(seed, rooms(6), primitive_catalog());
    CHECK(again.sub_seed == h.sub_seed);
    CHECK(again.house.mesh.positions_m == h.house.mesh.positions_m);
  }
}

TEST_CASE("house generator: no valid layout within max_attempts is an error naming the reasons", "[house]") {
  scene::GeneratorConfig config = rooms(6);
  config.max_attempts = 1;
  config.validation.view_distance_m = 0.01;  // nothing can be seen from so close
  try {
    scene::generate_house(7, config, primitive_catalog());
    FAIL("no error");
  } catch (const Error& e) {
    const std::string message = e.what();
    CHECK(message.find(cat("house 7 (", scene::scene_name(7), "): no valid layout in 1 attempts (")) == 0);
    CHECK(message.find("object_not_seen x1") != std::string::npos);
  }
  config = rooms(6);
  config.max_attempts = 0;
  CHECK_THROWS_WITH(scene::generate_house(7, config, primitive_catalog()), "generator: max_attempts = 0: must be in [1, 1000]");
}

TEST_CASE("house generator: every object is reachable from every room", "[house]") {
  for (std::uint64_t seed : {5, 6}) {
    const scene::GeneratedHouse h = scene::generate_house(seed, rooms(6), primitive_catalog());
    REQUIRE(h.validation.navmesh != nullptr);
    sim::NavMeshQuery planner(h.validation.navmesh);
    for (const scene::Room& room : h.layout.plan.rooms) {
      const std::optional<Vec3f> start = room_point(*h.validation.navmesh, room);
      INFO("seed " << seed << ", room " << room.region_id);
      REQUIRE(start.has_value());
      for (size_t i = 0; i < h.layout.objects.size(); ++i) {
        INFO("object " << i << " (" << h.layout.objects[i].item->category << ")");
        const auto d = planner.distance_to_nearest(*start, h.validation.view_points_m[i]);
        REQUIRE(d.has_value());
        CHECK(std::isfinite(*d));
      }
    }
  }
}

TEST_CASE("house generator: a primitive scene loads and renders with consistent instances", "[house]") {
  const TempDir dir;
  const scene::GeneratedHouse h = scene::generate_house(8, rooms(6), primitive_catalog());
  const scene::Hm3dScenePaths paths = scene::write_hm3d_scene(dir.root(), "val", h.name, h.house, h.info);
  const sim::SceneAssetPtr scene = sim::load_scene(paths.glb);
  const scene::SceneInfo info = scene::read_scene_info(paths.scene_info);
  const sim::SemanticAnnotations txt = sim::read_semantic_txt(paths.semantic_txt);
  auto caster = std::make_shared<const sim::RayCaster>(scene);
  auto renderer = sim::make_renderer(sim::RendererKind::embree, caster);
  REQUIRE(h.validation.navmesh != nullptr);

  std::set<std::uint32_t> seen_objects;
  size_t pixels = 0, unknown = 0;
  for (const scene::Room& room : h.layout.plan.rooms) {
    const std::optional<Vec3f> point = room_point(*h.validation.navmesh, room);
    REQUIRE(point.has_value());
    const Vec3f feet = *point;
    for (double yaw : {0.0, 90.0, 180.0, 270.0}) {
      Camera camera;
      camera.intrinsics.width_px = camera.intrinsics.height_px = 96;
      camera.pose.position_m = feet + Vec3f(0.0f, 1.5f, 0.0f);
      camera.pose.yaw_deg = yaw;
      camera.pose.pitch_deg = -30.0;
      sim::Frame frame;
      renderer->render(camera, &frame);
      for (std::uint32_t id : frame.instance.values()) {
        ++pixels;
        if (id == 0) {
          ++unknown;
          continue;
        }
        const sim::SemanticObject* annotated = txt.find(id);
        REQUIRE(annotated != nullptr);
        if (const scene::ObjectInfo* object = info.find(id)) {
          CHECK(object->category == annotated->category);
          seen_objects.insert(id);
        } else {
          const std::string& c = annotated->category;
          CHECK((c == "floor" || c == "wall" || c == "ceiling" || c == "stair" || c == "railing"));
        }
      }
    }
  }
  CHECK(unknown == 0);  // a closed house: every ray hits an annotated triangle
  CHECK(pixels == h.layout.plan.rooms.size() * 4 * 96 * 96);
  CHECK(seen_objects.size() >= h.layout.objects.size() / 3);
}

TEST_CASE("house generator: a Sweet Home 3D scene keeps its textures through the files", "[house][sh3d]") {
  scene::GeneratorConfig config = rooms(3);
  config.catalog = scene::CatalogSource::sh3d;
  config.assets_dir = source_dir() + "/assets";
  config.category_rules = source_dir() + "/configs/catalog_categories.json";
  if (!std::filesystem::is_directory(config.assets_dir + "/sh3d")) {
    WARN("skipped: no Sweet Home 3D assets (scripts/fetch-assets.sh)");
    return;
  }
  scene::ModelLoadReport report;
  const scene::FurnitureCatalog catalog = scene::make_generator_catalog(config, &report);
  CHECK(report.loaded > 100);
  const scene::GeneratedHouse h = scene::generate_house(9, config, catalog);
  CHECK(h.validation.ok());
  // Sweet Home 3D models, and primitives only for the categories it lacks (pillows, shoes ...)
  size_t fallbacks = 0;
  for (const scene::ObjectInfo& o : h.info.objects) {
    CHECK((o.source.rfind("sh3d-", 0) == 0 || o.source == "primitives"));
    fallbacks += o.source == "primitives";
  }
  CHECK(static_cast<int>(fallbacks) == scene::count_primitive_fallbacks(h.layout));
  CHECK(fallbacks < h.info.objects.size() / 2);
  const TempDir dir;
  const scene::Hm3dScenePaths paths = scene::write_hm3d_scene(dir.root(), "val", h.name, h.house, h.info);
  const sim::SceneAssetPtr scene = sim::load_scene(paths.glb);
  CHECK(scene->mesh.triangle_count() == h.house.mesh.triangle_count());
  CHECK_FALSE(h.house.mesh.textures.empty());
  CHECK(scene->mesh.textures.size() == h.house.mesh.textures.size());
  std::set<std::uint32_t> ids(scene->triangle_instance.begin(), scene->triangle_instance.end());
  CHECK(ids.count(0) == 0);
  CHECK(ids.size() == h.house.semantics.objects().size());
}

}  // namespace stegnav::test
