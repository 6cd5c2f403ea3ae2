// Choosing the island and measuring view points, on a closed room written inline.
#include <catch2/catch.hpp>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "stegnav/dataset/generation_scene.hpp"
#include "stegnav/dataset/goat_generator.hpp"
#include "stegnav/sim/scene_loader.hpp"
#include "support/mesh_builders.hpp"
#include "support/scene_files.hpp"
#include "support/temp_dir.hpp"

namespace stegnav::test {
namespace {

using namespace stegnav::dataset;

// A closed 6 m x 6 m room (its roof is a larger island than its floor) with
// a 0.5 m box "chair" on the floor at (1, 0, 1). Returns the scene folder.
std::string write_closed_room(const TempDir& dir) {
  TriangleMesh mesh = make_room(6.0f, 6.0f, 2.5f, 0.1f, Ceiling::closed);
  const std::uint32_t chair = add_material(&mesh, "chair", Vec3f(0.8f, 0.1f, 0.1f));
  const Vec3f lo(0.75f, 0.0f, 0.75f), hi(1.25f, 0.8f, 1.25f);
  add_box(&mesh, lo, hi, chair);
  const sim::SemanticAnnotations annotations = make_annotations({"floor", "wall", "ceiling", "chair"});
  const std::string folder = dir.path("00000-room");
  write_hm3d_scene(folder, "room", mesh, instances_by_material(mesh, {1, 2, 3, 4}), annotations);

  scene::SceneInfo info;
  info.scene = "00000-room";
  info.wall_height_m = 2.5;
  scene::RoomInfo room;
  room.region_id = 0;
  room.type = "kitchen";
  room.polygon_xz = {{-3, -3}, {-3, 3}, {3, 3}, {3, -3}};
  room.area_m2 = 36.0;
  room.floor_id = 1;
  room.ceiling_id = 3;
  info.rooms.push_back(room);
  scene::ObjectInfo object;
  object.id = 4;
  object.category = "chair";
  object.source = "test";
  object.item_id = "test#chair";
  object.item_name = "Box chair";
  object.bounds_m.extend(lo);
  object.bounds_m.extend(hi);
  object.region_id = 0;
  object.room_type = "kitchen";
  object.color = "red";
  object.mount = "floor";
  object.on = {1, "floor"};
  info.objects.push_back(object);
  scene::write_scene_info(folder + "/room.scene_info.json", info);
  return folder;
}

}  // namespace

TEST_CASE("generation scene: the island is the one the goals are reachable from, not the roof", "[dataset]") {
  const TempDir dir;
  const GenerationScene scene(write_closed_room(dir), "test/00000-room/room.glb", SceneGoalConfig{});
  const sim::NavMesh& navmesh = *scene.navmesh();
  REQUIRE(navmesh.islands().size() >= 2);
  CHECK(scene.island() != 0);  // island 0 is the roof
  CHECK(navmesh.islands()[0].area_m2 > navmesh.islands()[static_cast<size_t>(scene.island())].area_m2);
  CHECK(navmesh.islands()[0].bounds_m.min_m.y() > 2.0f);
  REQUIRE(scene.goals().size() == 1);
  const SceneGoal& chair = scene.goals().front();
  CHECK(chair.id.str() == "chair_4");
  // every kept view point is on the floor (the navmesh lies within a cell
  // height, 0.05 m, above it), within 1 m of the box, seen well
  REQUIRE(chair.view_points.size() >= 20);
  for (const ViewPoint& view : chair.view_points) {
    CHECK(std::abs(view.agent_state.position_m.y()) < 0.1f);
    CHECK(view.iou >= 0.1);
  }
  // nothing stands between the chair and any view point in this room
  CHECK(chair.view_points.front().iou == Approx(1.0).margin(0.02));

  // episodes start on the floor, not the roof
  GoatGeneratorConfig config;
  config.episodes = 3;
  const GoatFile file = generate_goat_file(scene, config, 1, {dir.path("out"), "room/images"});
  for (const GoatEpisode& episode : file.episodes) {
    CHECK(std::abs(episode.start.position_m.y()) < 0.1f);
    for (const Subtask& task : episode.tasks) CHECK(task.object_category == "chair");
  }
  const GoalInstance& instance = file.goals.at("room.glb_chair").front();
  // the only chair: its category says it (a colour or room only at GOAT-Bench's rates)
  CHECK(instance.lang_desc.find("chair") != std::string::npos);
  CHECK(instance.lang_desc.size() < 60);
}

TEST_CASE("object visibility: a low wall in front hides about half the object", "[dataset]") {
  TriangleMesh mesh = make_plane(Vec2f(-3, -3), Vec2f(3, 3), 0.0f);
  const std::uint32_t box = add_material(&mesh, "box", Vec3f(0.8f, 0.1f, 0.1f));
  const std::uint32_t wall = add_material(&mesh, "wall", Vec3f(0.5f, 0.5f, 0.5f));
  add_box(&mesh, Vec3f(-0.5f, 0.0f, -2.5f), Vec3f(0.5f, 1.0f, -1.5f), box);
  add_box(&mesh, Vec3f(-2.0f, 0.0f, -1.0f), Vec3f(2.0f, 0.5f, -0.9f), wall);
  auto scene = sim::make_scene_asset("wall", mesh, instances_by_material(mesh, {1, 2, 3}),
                                     make_annotations({"floor", "box", "wall"}));
  auto caster = std::make_shared<const sim::RayCaster>(scene);
  const ObjectVisibility object(caster, 2);
  Camera camera;
  camera.intrinsics = {128, 128, 90.0};
  camera.pose.position_m = Vec3f(0.0f, 0.5f, 1.0f);  // level with the wall's top
  const ObjectView view = object.measure(camera);
  CHECK(view.box_in_frame);
  CHECK(view.unoccluded_px > 200);
  CHECK(view.visible_fraction() > 0.35);
  CHECK(view.visible_fraction() < 0.65);
  // from above the wall nothing hides it
  camera.pose.position_m = Vec3f(0.0f, 3.0f, 1.0f);
  camera.pose.pitch_deg = -45.0;
  CHECK(object.measure(camera).visible_fraction() == Approx(1.0).margin(0.01));
}

}  // namespace stegnav::test
