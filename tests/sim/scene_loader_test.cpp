#include <catch2/catch.hpp>

#include <fstream>

#include <nlohmann/json.hpp>

#include "stegnav/scene/glb_writer.hpp"
#include "stegnav/sim/scene_loader.hpp"
#include "support/glb_inspect.hpp"
#include "support/mesh_builders.hpp"
#include "support/scene_files.hpp"
#include "support/temp_dir.hpp"
#include "support/eval_runs.hpp"

using namespace stegnav;

namespace {

using test::write_text;

// Two boxes of different instances standing in a room.
TriangleMesh two_box_room() {
  TriangleMesh mesh = test::make_room(6.0f, 6.0f, 3.0f, 0.1f);
  const auto red = test::add_material(&mesh, "red", Vec3f(1, 0, 0));
  const auto blue = test::add_material(&mesh, "blue", Vec3f(0, 0, 1));
  test::add_box(&mesh, Vec3f(-2, 0, -2), Vec3f(-1, 1, -1), red);
  test::add_box(&mesh, Vec3f(1, 0, -2), Vec3f(2, 1, -1), blue);
  return mesh;
}

}  // namespace

TEST_CASE("a glb loads with its materials and bounds", "[sim]") {
  test::TempDir dir;
  const TriangleMesh room = two_box_room();
  const std::string path = dir.path("room.glb");
  scene::write_glb(path, room);
  const TriangleMesh loaded = sim::load_mesh(path);
  CHECK(loaded.triangle_count() == room.triangle_count());
  CHECK(loaded.bounds().min_m.isApprox(room.bounds().min_m, 1e-5f));
  CHECK(loaded.bounds().max_m.isApprox(room.bounds().max_m, 1e-5f));
  bool found_red = false;
  for (const Material& m : loaded.materials) found_red |= m.name == "red" && m.base_color.isApprox(Vec3f(1, 0, 0));
  CHECK(found_red);
}

TEST_CASE("semantic.txt and a vertex-colour semantic glb give every triangle its instance", "[sim]") {
  test::TempDir dir;
  const TriangleMesh room = two_box_room();
  // materials: floor, wall, ceiling, red box, blue box -> instances 1..5
  const auto annotations = test::make_annotations({"floor", "wall", "ceiling", "chair", "table"});
  const auto instances = test::instances_by_material(room, {1, 2, 3, 4, 5});
  const std::string path = test::write_hm3d_scene(dir.root(), "house", room, instances, annotations);

  const auto asset = sim::load_scene(path);
  CHECK(asset->name == "house");
  CHECK(asset->semantics.objects().size() == 5);
  REQUIRE(asset->triangle_instance.size() == asset->mesh.triangle_count());
  // the loader reorders triangles by material; compare per material
  for (size_t t = 0; t < asset->mesh.triangle_count(); ++t) {
    const std::string& material = asset->mesh.materials[asset->mesh.triangle_material[t]].name;
    const std::uint32_t id = asset->triangle_instance[t];
    const std::string category = asset->semantics.find(id) ? asset->semantics.find(id)->category : "none";
    if (material == "red") CHECK(category == "chair");
    if (material == "blue") CHECK(category == "table");
    if (material == "floor") CHECK(category == "floor");
  }
}

TEST_CASE("a scene without semantic files loads with instance 0 everywhere", "[sim]") {
  test::TempDir dir;
  const std::string path = dir.path("plain.glb");
  scene::write_glb(path, two_box_room());
  const auto asset = sim::load_scene(path);
  CHECK(asset->triangle_instance.empty());
  CHECK(asset->instance_of_triangle(0) == 0);
}

TEST_CASE("HM3D's .basis infix is dropped when finding the semantic files", "[sim]") {
  CHECK(sim::semantic_txt_path("a/TEEsavR23oF.basis.glb") == "a/TEEsavR23oF.semantic.txt");
  CHECK(sim::semantic_mesh_path("a/house.glb") == "a/house.semantic.glb");
}

TEST_CASE("bad scene files give one clear error naming the file", "[sim]") {
  test::TempDir dir;
  SECTION("missing file") {
    CHECK_THROWS_WITH(sim::load_scene(dir.path("nothing.glb")),
                      Catch::Contains("nothing.glb") && Catch::Contains("cannot open file"));
  }
  SECTION("unsupported format") {
    write_text(dir.path("mesh.stl"), "solid x\nendsolid x\n");
    CHECK_THROWS_WITH(sim::load_mesh(dir.path("mesh.stl")),
                      Catch::Contains("mesh.stl") && Catch::Contains("unsupported mesh format"));
  }
  SECTION("corrupt glb") {
    write_text(dir.path("broken.glb"), std::string("glTF\x02\x00\x00\x00garbage-garbage", 23));
    CHECK_THROWS_WITH(sim::load_mesh(dir.path("broken.glb")),
                      Catch::Contains("broken.glb") && Catch::Contains("cannot load mesh"));
  }
  SECTION("truncated glb") {
    const auto bytes = scene::encode_glb(two_box_room());
    write_text(dir.path("cut.glb"), std::string(bytes.begin(), bytes.begin() + bytes.size() / 2));
    CHECK_THROWS_WITH(sim::load_mesh(dir.path("cut.glb")), Catch::Contains("cut.glb"));
  }
  SECTION("malformed semantic.txt line names file and line") {
    const TriangleMesh room = two_box_room();
    const auto annotations = test::make_annotations({"floor", "wall", "ceiling", "chair", "table"});
    const std::string path = test::write_hm3d_scene(dir.root(), "house", room,
                                                    test::instances_by_material(room, {1, 2, 3, 4, 5}),
                                                    annotations);
    write_text(dir.path("house.semantic.txt"), "HM3D Semantic Annotations\n1,FF0000,\"chair\",0\n2,12345,\"table\n");
    CHECK_THROWS_WITH(sim::load_scene(path), Catch::Contains("house.semantic.txt:3:"));
  }
  SECTION("semantic.txt without its semantic glb") {
    scene::write_glb(dir.path("lonely.glb"), two_box_room());
    write_text(dir.path("lonely.semantic.txt"), "HM3D Semantic Annotations\n1,FF0000,\"chair\",0\n");
    CHECK_THROWS_WITH(sim::load_scene(dir.path("lonely.glb")), Catch::Contains("lonely.semantic.glb"));
  }
}

TEST_CASE("a glTF with an external buffer and texture loads like the glb, and a stage config sets its up axis", "[sim]") {
  // the same textured quad written as .gltf + .bin + .png (as exporters such
  // as Blender write it) and as one .glb
  test::TempDir dir;
  const TriangleMesh quad = test::make_textured_quad();
  scene::write_glb(dir.path("quad.glb"), quad);
  const test::GlbFile glb = test::parse_glb(test::read_file_bytes(dir.path("quad.glb")));
  const nlohmann::json& glb_json = glb.json;
  const std::string bin(glb.bin.begin(), glb.bin.end());
  nlohmann::json gltf = glb_json;
  gltf["buffers"] = nlohmann::json::array({{{"uri", "quad.bin"}, {"byteLength", bin.size()}}});
  // the texture out of the buffer into its own PNG file
  for (nlohmann::json& image : gltf["images"]) {
    const nlohmann::json& view = glb_json["bufferViews"][image["bufferView"].get<size_t>()];
    test::write_text(dir.path("texture.png"),
                     bin.substr(view.value("byteOffset", size_t{0}), view["byteLength"].get<size_t>()));
    image = {{"uri", "texture.png"}};
  }
  test::write_text(dir.path("quad.bin"), bin);
  test::write_text(dir.path("quad.gltf"), gltf.dump());
  const sim::SceneAssetPtr from_glb = sim::load_scene(dir.path("quad.glb"));
  const sim::SceneAssetPtr from_gltf = sim::load_scene(dir.path("quad.gltf"));
  REQUIRE(from_gltf->mesh.triangle_count() == from_glb->mesh.triangle_count());
  CHECK(from_gltf->mesh.positions_m == from_glb->mesh.positions_m);
  REQUIRE(from_gltf->mesh.textures.size() == 1);
  CHECK(from_gltf->mesh.textures[0].image == from_glb->mesh.textures[0].image);

  // habitat-sim's stage config: up (0, 0, 1) turns the file z-up; an explicit axis wins
  test::write_text(dir.path("quad.stage_config.json"), R"({"up": [0, 0, 1], "front": [0, 1, 0]})");
  REQUIRE(sim::stage_config_beside(dir.path("quad.gltf")) == dir.path("quad.stage_config.json"));
  const sim::SceneAssetPtr staged = sim::load_scene(dir.path("quad.gltf"));
  for (size_t i = 0; i < staged->mesh.positions_m.size(); ++i) {
    const Vec3f& p = from_glb->mesh.positions_m[i];
    CHECK(staged->mesh.positions_m[i].isApprox(Vec3f(p.x(), p.z(), -p.y())));
  }
  sim::SceneLoadOptions as_y;
  as_y.up = sim::UpAxis::y;
  CHECK(sim::load_scene(dir.path("quad.gltf"), as_y)->mesh.positions_m == from_glb->mesh.positions_m);
  test::write_text(dir.path("quad.stage_config.json"), R"({"up": "z"})");
  CHECK_THROWS_WITH(sim::load_scene(dir.path("quad.gltf")),
                    Catch::Contains("quad.stage_config.json: up: expected three numbers, got \"z\""));
}

TEST_CASE("an OBJ mesh loads through the same path", "[sim]") {
  test::TempDir dir;
  write_text(dir.path("tri.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n");
  const TriangleMesh mesh = sim::load_mesh(dir.path("tri.obj"));
  CHECK(mesh.triangle_count() == 2);
  CHECK(mesh.bounds().max_m.isApprox(Vec3f(1, 1, 0)));
}
