// Generated houses on disk in HM3D's layout, read back by the simulator.
#include "stegnav/scene/hm3d_writer.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <unordered_map>

#include <nlohmann/json.hpp>

#include "scene/house_fixtures.hpp"
#include "stegnav/core/error.hpp"
#include "stegnav/scene/house_generator.hpp"
#include "stegnav/sim/scene_loader.hpp"
#include "support/glb_inspect.hpp"
#include "support/temp_dir.hpp"
#include "support/scene_files.hpp"

namespace stegnav::test {
namespace {

scene::GeneratorConfig six_rooms() {
  scene::GeneratorConfig config;
  config.plan.min_rooms = config.plan.max_rooms = 6;
  return config;
}

scene::Hm3dScenePaths write_house(const std::string& root, std::uint64_t seed) {
  const scene::GeneratedHouse h = scene::generate_house(seed, six_rooms(), primitive_catalog());
  return scene::write_hm3d_scene(root, "val", h.name, h.house, h.info);
}

std::uint64_t centroid_key(const TriangleMesh& mesh, size_t t) {
  const Vec3f c = (mesh.positions_m[mesh.indices[3 * t]] + mesh.positions_m[mesh.indices[3 * t + 1]] +
                   mesh.positions_m[mesh.indices[3 * t + 2]]) / 3.0f;
  auto q = [](float v) { return static_cast<std::uint64_t>(std::llround(v * 1000.0f) & 0x1FFFFF); };
  return (q(c.x()) << 42) | (q(c.y()) << 21) | q(c.z());
}

}  // namespace

TEST_CASE("hm3d writer: HM3D's folder layout and names", "[house]") {
  const scene::Hm3dScenePaths p = scene::hm3d_scene_paths("/data", "val", "00800-TEEsavR2");
  CHECK(p.dir == "/data/scenes/val/00800-TEEsavR2");
  CHECK(p.glb == "/data/scenes/val/00800-TEEsavR2/TEEsavR2.glb");
  CHECK(p.semantic_glb == "/data/scenes/val/00800-TEEsavR2/TEEsavR2.semantic.glb");
  CHECK(p.semantic_txt == "/data/scenes/val/00800-TEEsavR2/TEEsavR2.semantic.txt");
  CHECK(p.scene_info == "/data/scenes/val/00800-TEEsavR2/TEEsavR2.scene_info.json");
  CHECK(sim::semantic_txt_path(p.glb) == p.semantic_txt);
  CHECK(sim::semantic_mesh_path(p.glb) == p.semantic_glb);
  CHECK_THROWS_AS(scene::hm3d_scene_paths("/data", "val", "TEEsavR2"), Error);
  CHECK_THROWS_AS(scene::hm3d_scene_paths("/data", "val", "00800-a/b"), Error);
  CHECK_THROWS_AS(scene::hm3d_scene_paths("/data", "../x", "00800-ab"), Error);
}

TEST_CASE("hm3d writer: the same seed gives byte-identical files", "[house]") {
  const TempDir a, b;
  const scene::Hm3dScenePaths pa = write_house(a.root(), 11);
  const scene::Hm3dScenePaths pb = write_house(b.root(), 11);
  for (const auto& [fa, fb] : {std::pair{pa.glb, pb.glb}, std::pair{pa.semantic_glb, pb.semantic_glb},
                               std::pair{pa.semantic_txt, pb.semantic_txt}, std::pair{pa.scene_info, pb.scene_info}}) {
    INFO(fa);
    const auto bytes = read_file_bytes(fa);
    CHECK(bytes.size() > 100);
    CHECK(bytes == read_file_bytes(fb));
  }
  // another seed, another house
  const TempDir c;
  CHECK(read_file_bytes(write_house(c.root(), 12).glb) != read_file_bytes(pa.glb));
}

TEST_CASE("hm3d writer: semantic.txt reads back as written", "[house]") {
  const TempDir dir;
  const scene::GeneratedHouse h = scene::generate_house(3, six_rooms(), primitive_catalog());
  const scene::Hm3dScenePaths paths = scene::write_hm3d_scene(dir.root(), "val", h.name, h.house, h.info);
  const sim::SemanticAnnotations back = sim::read_semantic_txt(paths.semantic_txt);
  REQUIRE(back.objects().size() == h.house.semantics.objects().size());
  for (size_t i = 0; i < back.objects().size(); ++i) {
    const sim::SemanticObject& want = h.house.semantics.objects()[i];
    const sim::SemanticObject& got = back.objects()[i];
    CHECK(got.id == want.id);
    CHECK(got.color_rgb == want.color_rgb);
    CHECK(got.category == want.category);
    CHECK(got.region_id == want.region_id);
  }
}

TEST_CASE("hm3d writer: the simulator loads the scene as HM3D, instance ids intact", "[house]") {
  const TempDir dir;
  const scene::GeneratedHouse h = scene::generate_house(4, six_rooms(), primitive_catalog());
  const scene::Hm3dScenePaths paths = scene::write_hm3d_scene(dir.root(), "val", h.name, h.house, h.info);
  const sim::SceneAssetPtr scene = sim::load_scene(paths.glb);
  CHECK(scene->name == h.name.substr(6));
  REQUIRE(scene->mesh.triangle_count() == h.house.mesh.triangle_count());
  REQUIRE(scene->triangle_instance.size() == scene->mesh.triangle_count());
  CHECK(scene->semantics.objects().size() == h.house.semantics.objects().size());

  // the file groups triangles by material: match them by centroid
  std::unordered_map<std::uint64_t, std::uint32_t> written;
  size_t ambiguous = 0;
  for (size_t t = 0; t < h.house.mesh.triangle_count(); ++t) {
    auto [it, fresh] = written.emplace(centroid_key(h.house.mesh, t), h.house.triangle_instance[t]);
    if (!fresh && it->second != h.house.triangle_instance[t]) ++ambiguous;
  }
  CHECK(ambiguous == 0);
  size_t matched = 0, different = 0;
  for (size_t t = 0; t < scene->mesh.triangle_count(); ++t) {
    const auto it = written.find(centroid_key(scene->mesh, t));
    if (it == written.end()) continue;
    ++matched;
    if (it->second != scene->triangle_instance[t]) ++different;
  }
  CHECK(matched == scene->mesh.triangle_count());
  CHECK(different == 0);
  // the semantic mesh on disk: one coloured vertex per triangle corner
  const TriangleMesh semantic = sim::load_mesh(paths.semantic_glb, false);
  CHECK(semantic.vertex_count() == 3 * semantic.triangle_count());
  CHECK(semantic.colors.size() == semantic.vertex_count());
}

TEST_CASE("hm3d writer: the semantic mesh paints each triangle with its instance's colour", "[house]") {
  const scene::FurnitureCatalog catalog = box_catalog();
  const scene::HouseLayout layout = hand_layout(catalog);
  const scene::HouseMesh house = scene::build_house_mesh(layout, catalog, {});
  const TriangleMesh semantic = scene::make_semantic_mesh(house);
  REQUIRE(semantic.triangle_count() == house.mesh.triangle_count());
  semantic.validate("semantic");
  CHECK(semantic.uvs.empty());
  for (size_t t = 0; t < semantic.triangle_count(); ++t) {
    const std::uint32_t rgb = house.semantics.find(house.triangle_instance[t])->color_rgb;
    for (int k = 0; k < 3; ++k) {
      const Vec3f c = semantic.colors[semantic.indices[3 * t + k]] * 255.0f;
      const std::uint32_t got = (static_cast<std::uint32_t>(std::lround(c.x())) << 16) |
                                (static_cast<std::uint32_t>(std::lround(c.y())) << 8) |
                                static_cast<std::uint32_t>(std::lround(c.z()));
      CHECK(got == rgb);
      CHECK(semantic.positions_m[semantic.indices[3 * t + k]] == house.mesh.positions_m[house.mesh.indices[3 * t + k]]);
    }
  }
}

}  // namespace stegnav::test
