// Tests of the test-support HM3D scene writer (tests/support/scene_files.hpp).
#include "support/scene_files.hpp"

#include <catch2/catch.hpp>

#include <filesystem>

#include "stegnav/core/error.hpp"
#include "support/glb_inspect.hpp"
#include "support/mesh_builders.hpp"
#include "support/temp_dir.hpp"

namespace stegnav::test {
namespace {

std::uint32_t rgb_key(const Vec3f& c) {
  auto byte = [](float v) { return static_cast<std::uint32_t>(std::lround(v * 255.0f)); };
  return (byte(c.x()) << 16) | (byte(c.y()) << 8) | byte(c.z());
}

}  // namespace

TEST_CASE("scene files: HM3D layout with an instance colour per semantic triangle", "[scene][support]") {
  const TempDir dir;
  const TriangleMesh room = make_room(4.0f, 3.0f, 2.5f, 0.1f);
  const sim::SemanticAnnotations annotations = make_annotations({"floor", "wall"});
  // floor -> 1, walls -> 2, ceiling -> 0 (unknown)
  const std::vector<std::uint32_t> instances = instances_by_material(room, {1, 2});
  const std::string glb = write_hm3d_scene(dir.path("scenes"), "room", room, instances, annotations);
  CHECK(glb == dir.path("scenes/room.glb"));
  REQUIRE(std::filesystem::exists(dir.path("scenes/room.semantic.glb")));
  REQUIRE(std::filesystem::exists(dir.path("scenes/room.semantic.txt")));

  const sim::SemanticAnnotations read_back = sim::read_semantic_txt(dir.path("scenes/room.semantic.txt"));
  CHECK(read_back.objects().size() == 2);
  CHECK(read_back.find(2)->category == "wall");

  const TriangleMesh render = glb_to_mesh(parse_glb(read_file_bytes(glb)));
  CHECK(render.triangle_count() == room.triangle_count());
  const TriangleMesh semantic =
      glb_to_mesh(parse_glb(read_file_bytes(dir.path("scenes/room.semantic.glb"))));
  REQUIRE(semantic.triangle_count() == room.triangle_count());
  CHECK(semantic.vertex_count() == 3 * semantic.triangle_count());
  REQUIRE(semantic.colors.size() == semantic.vertex_count());
  for (size_t t = 0; t < semantic.triangle_count(); ++t) {
    const std::uint32_t want = instances_by_material(semantic, {1, 2})[t];
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t key = rgb_key(semantic.colors[semantic.indices[3 * t + k]]);
      CHECK(read_back.id_for_color(key) == want);
      if (want == 0) CHECK(key == 0);
    }
  }
}

TEST_CASE("scene files: the semantic mesh keeps triangle order and drops textures", "[scene][support]") {
  const TriangleMesh quad = make_textured_quad();
  const sim::SemanticAnnotations annotations = make_annotations({"painting"});
  const TriangleMesh semantic = make_semantic_mesh(quad, {1, 0}, annotations);
  semantic.validate("semantic quad");
  CHECK(semantic.textures.empty());
  CHECK(semantic.uvs.empty());
  CHECK(semantic.materials[0].texture == -1);
  for (size_t i = 0; i < quad.indices.size(); ++i) {
    CHECK(semantic.positions_m[semantic.indices[i]] == quad.positions_m[quad.indices[i]]);
  }
  CHECK(rgb_key(semantic.colors[0]) == annotations.find(1)->color_rgb);
  CHECK(rgb_key(semantic.colors[3]) == 0);
}

TEST_CASE("scene files: bad instance lists are errors", "[scene][support]") {
  const TriangleMesh quad = make_textured_quad();
  const sim::SemanticAnnotations annotations = make_annotations({"painting"});
  CHECK_THROWS_WITH(make_semantic_mesh(quad, {1}, annotations),
                    "semantic mesh: 1 instance ids for 2 triangles");
  CHECK_THROWS_WITH(make_semantic_mesh(quad, {1, 5}, annotations),
                    "semantic mesh: instance 5 is not annotated");
  const sim::SemanticAnnotations black({{1, 0x000000, "void", -1}});
  CHECK_THROWS_AS(make_semantic_mesh(quad, {1, 1}, black), Error);
}

TEST_CASE("scene files: generated annotation colours are distinct and not black", "[scene][support]") {
  const std::vector<std::string> categories(5000, "thing");
  const sim::SemanticAnnotations annotations = make_annotations(categories);  // throws on a clash
  for (const sim::SemanticObject& object : annotations.objects()) CHECK(object.color_rgb != 0);
  CHECK(annotations.objects().back().id == 5000);
}

}  // namespace stegnav::test
