#include "stegnav/scene/glb_writer.hpp"

#include <catch2/catch.hpp>

#include <set>

#include <nlohmann/json.hpp>

#include "stegnav/core/error.hpp"
#include "support/glb_inspect.hpp"
#include "support/mesh_builders.hpp"
#include "support/temp_dir.hpp"

namespace stegnav::scene {
namespace {

using nlohmann::json;

std::uint32_t u32_at(const std::vector<std::uint8_t>& bytes, size_t offset) {
  return bytes[offset] | (bytes[offset + 1] << 8) | (bytes[offset + 2] << 16) |
         (static_cast<std::uint32_t>(bytes[offset + 3]) << 24);
}

// A room whose wall triangles also carry vertex colours.
TriangleMesh colored_room() {
  TriangleMesh mesh = test::make_room(4.0f, 3.0f, 2.5f, 0.1f);
  mesh.colors.resize(mesh.vertex_count());
  for (size_t v = 0; v < mesh.colors.size(); ++v) {
    mesh.colors[v] = Vec3f(v % 7 / 6.0f, v % 5 / 4.0f, 1.0f);
  }
  return mesh;
}

// Each triangle as its three corners (in order), for order-free comparison.
std::multiset<std::array<float, 9>> triangle_set(const TriangleMesh& mesh) {
  std::multiset<std::array<float, 9>> triangles;
  for (size_t t = 0; t < mesh.triangle_count(); ++t) {
    std::array<float, 9> corners{};
    for (int k = 0; k < 9; ++k) corners[k] = mesh.positions_m[mesh.indices[3 * t + k / 3]][k % 3];
    triangles.insert(corners);
  }
  return triangles;
}

}  // namespace

TEST_CASE("glb writer: header, chunk types, lengths and padding", "[scene]") {
  const std::vector<std::uint8_t> bytes = encode_glb(test::make_textured_quad());
  REQUIRE(bytes.size() > 28);
  CHECK(std::string(bytes.begin(), bytes.begin() + 4) == "glTF");
  CHECK(u32_at(bytes, 4) == 2);
  CHECK(u32_at(bytes, 8) == bytes.size());
  CHECK(bytes.size() % 4 == 0);

  // JSON chunk: 4-aligned, starting with '{', padded with spaces only
  const std::uint32_t json_length = u32_at(bytes, 12);
  CHECK(std::string(bytes.begin() + 16, bytes.begin() + 20) == "JSON");
  CHECK(json_length % 4 == 0);
  const std::string text(bytes.begin() + 20, bytes.begin() + 20 + json_length);
  CHECK(text.front() == '{');
  const size_t closing = text.find_last_of('}');
  CHECK(text.find_first_not_of(' ', closing + 1) == std::string::npos);
  CHECK(text.size() - closing - 1 < 4);

  // BIN chunk right after, filling the file; the buffer is exactly its bytes
  const size_t bin_header = 20 + json_length;
  CHECK(std::string(bytes.begin() + bin_header + 4, bytes.begin() + bin_header + 8) ==
        std::string("BIN\0", 4));
  const std::uint32_t bin_length = u32_at(bytes, bin_header);
  CHECK(bin_length % 4 == 0);
  CHECK(bin_header + 8 + bin_length == bytes.size());
  const test::GlbFile glb = test::parse_glb(bytes);
  CHECK(glb.json["buffers"][0]["byteLength"] == bin_length);
}

TEST_CASE("glb writer: views are aligned and the BIN padding is zeros", "[scene]") {
  TriangleMesh mesh = test::make_textured_quad(1.0f, Vec3f::Zero(), 3);  // a 6 x 6 PNG: odd size
  const test::GlbFile glb = test::parse_glb(encode_glb(mesh));
  std::vector<bool> covered(glb.bin.size(), false);
  for (const json& view : glb.json["bufferViews"]) {
    const size_t offset = view["byteOffset"], length = view["byteLength"];
    CHECK(offset % 4 == 0);
    REQUIRE(offset + length <= glb.bin.size());
    for (size_t i = offset; i < offset + length; ++i) covered[i] = true;
  }
  for (size_t i = 0; i < glb.bin.size(); ++i) {
    if (!covered[i]) CHECK(glb.bin[i] == 0);
  }
}

TEST_CASE("glb writer: output is byte-deterministic", "[scene]") {
  const TriangleMesh scene = test::make_tessellated_scene(5000);
  CHECK(encode_glb(scene) == encode_glb(scene));
  CHECK(encode_glb(test::make_tessellated_scene(5000)) == encode_glb(scene));
  const TriangleMesh quad = test::make_textured_quad();
  CHECK(encode_glb(quad) == encode_glb(TriangleMesh(quad)));
}

TEST_CASE("glb writer: one node, one mesh, a primitive per used material", "[scene]") {
  TriangleMesh mesh = test::make_room(4.0f, 3.0f, 2.5f, 0.1f);
  test::add_material(&mesh, "unused", Vec3f(0.1f, 0.2f, 0.3f));
  const test::GlbFile glb = test::parse_glb(encode_glb(mesh));
  const json& gltf = glb.json;
  CHECK(gltf["asset"]["version"] == "2.0");
  CHECK(gltf["scene"] == 0);
  CHECK(gltf["scenes"][0]["nodes"] == json::array({0}));
  REQUIRE(gltf["nodes"].size() == 1);
  CHECK(gltf["nodes"][0] == json{{"mesh", 0}});  // no transform: identity
  REQUIRE(gltf["meshes"].size() == 1);

  const json& primitives = gltf["meshes"][0]["primitives"];
  REQUIRE(primitives.size() == 3);  // floor, wall, ceiling; not "unused"
  REQUIRE(gltf["materials"].size() == 4);
  for (size_t p = 0; p < primitives.size(); ++p) {
    const json& primitive = primitives[p];
    CHECK(primitive["material"] == p);
    CHECK(primitive["mode"] == 4);
    CHECK(primitive["attributes"].contains("POSITION"));
    CHECK(primitive["attributes"].contains("NORMAL"));
    CHECK_FALSE(primitive["attributes"].contains("TEXCOORD_0"));
    CHECK_FALSE(primitive["attributes"].contains("COLOR_0"));
    const json& indices = gltf["accessors"][primitive["indices"].get<int>()];
    CHECK(indices["componentType"] == 5125);
    CHECK(indices["type"] == "SCALAR");
    CHECK(gltf["bufferViews"][indices["bufferView"].get<int>()]["target"] == 34963);
  }
  // the floor slab and the ceiling are one box (24 vertices, 36 indices) each
  const json& floor_position = gltf["accessors"][primitives[0]["attributes"]["POSITION"].get<int>()];
  CHECK(floor_position["count"] == 24);
  CHECK(floor_position["componentType"] == 5126);
  CHECK(floor_position["type"] == "VEC3");
  CHECK(floor_position["min"] == json::array({-2.1f, -0.1f, -1.6f}));
  CHECK(floor_position["max"] == json::array({2.1f, 0.0f, 1.6f}));
  CHECK(gltf["accessors"][primitives[0]["indices"].get<int>()]["count"] == 36);
  CHECK(gltf["accessors"][primitives[1]["indices"].get<int>()]["count"] == 4 * 36);
}

TEST_CASE("glb writer: PBR materials from base colours", "[scene]") {
  const TriangleMesh mesh = test::make_room(4.0f, 3.0f, 2.5f, 0.1f);
  const test::GlbFile glb = test::parse_glb(encode_glb(mesh));
  const json& wall = glb.json["materials"][1];
  CHECK(wall["name"] == "wall");
  const json& pbr = wall["pbrMetallicRoughness"];
  CHECK(pbr["baseColorFactor"] == json::array({0.8f, 0.7f, 0.6f, 1.0}));
  CHECK(pbr["metallicFactor"] == 0.0);
  CHECK(pbr["roughnessFactor"] == 1.0);
  CHECK_FALSE(pbr.contains("baseColorTexture"));
}

TEST_CASE("glb writer: geometry reads back unchanged", "[scene]") {
  const TriangleMesh mesh = colored_room();
  const TriangleMesh back = test::glb_to_mesh(test::parse_glb(encode_glb(mesh)));
  REQUIRE(back.triangle_count() == mesh.triangle_count());
  CHECK(triangle_set(back) == triangle_set(mesh));
  // primitives keep only their vertices; a room's boxes share none
  CHECK(back.vertex_count() == mesh.vertex_count());
  REQUIRE(back.colors.size() == back.vertex_count());
  CHECK(back.uvs.empty());
  // one material: the order is kept, so colours compare vertex by vertex
  TriangleMesh sphere;
  test::add_material(&sphere, "ball", Vec3f::Ones());
  sphere.colors.push_back(Vec3f::Ones());  // carry colours from the first vertex on
  sphere.positions_m.push_back(Vec3f::Zero());
  test::add_uv_sphere(&sphere, Vec3f(1, 2, 3), 0.5f, 12, 6, 0);
  for (size_t v = 0; v < sphere.colors.size(); ++v) sphere.colors[v] = Vec3f(v / 100.0f, 0.5f, 0.25f);
  const TriangleMesh sphere_back = test::glb_to_mesh(test::parse_glb(encode_glb(sphere)));
  REQUIRE(sphere_back.triangle_count() == sphere.triangle_count());
  for (size_t i = 0; i < sphere.indices.size(); ++i) {
    CHECK(sphere_back.positions_m[sphere_back.indices[i]] == sphere.positions_m[sphere.indices[i]]);
    CHECK(sphere_back.colors[sphere_back.indices[i]] == sphere.colors[sphere.indices[i]]);
  }
  // unused vertices (the extra first one, two pole seam copies) are dropped
  const std::set<std::uint32_t> used(sphere.indices.begin(), sphere.indices.end());
  CHECK(used.size() < sphere.vertex_count());
  CHECK(sphere_back.vertex_count() == used.size());
}

TEST_CASE("glb writer: COLOR_0 is FLOAT VEC4 with alpha 1 and can be left out", "[scene]") {
  const TriangleMesh mesh = colored_room();
  const test::GlbFile glb = test::parse_glb(encode_glb(mesh));
  const json& primitive = glb.json["meshes"][0]["primitives"][0];
  const json& color = glb.json["accessors"][primitive["attributes"]["COLOR_0"].get<int>()];
  CHECK(color["componentType"] == 5126);
  CHECK(color["type"] == "VEC4");
  const std::vector<float> rgba = test::accessor_floats(glb, primitive["attributes"]["COLOR_0"]);
  REQUIRE(rgba.size() == 4 * 24);
  for (size_t v = 0; v < 24; ++v) CHECK(rgba[4 * v + 3] == 1.0f);
  GlbWriteOptions options;
  options.write_vertex_colors = false;
  const test::GlbFile plain = test::parse_glb(encode_glb(mesh, options));
  CHECK_FALSE(plain.json["meshes"][0]["primitives"][0]["attributes"].contains("COLOR_0"));
}

TEST_CASE("glb writer: normals are unit and flat on box faces", "[scene]") {
  TriangleMesh box;
  test::add_material(&box, "box", Vec3f::Ones());
  test::add_box(&box, Vec3f(-1, 0, -2), Vec3f(1, 3, 2), 0);
  const test::GlbFile glb = test::parse_glb(encode_glb(box));
  const json& attributes = glb.json["meshes"][0]["primitives"][0]["attributes"];
  const std::vector<float> positions = test::accessor_floats(glb, attributes["POSITION"]);
  const std::vector<float> normals = test::accessor_floats(glb, attributes["NORMAL"]);
  REQUIRE(normals.size() == 24 * 3);
  for (size_t v = 0; v < 24; ++v) {
    const Vec3f n(normals[3 * v], normals[3 * v + 1], normals[3 * v + 2]);
    const Vec3f p(positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]);
    CHECK(n.norm() == Approx(1.0f));
    // an axis, pointing out of the box centre (0, 1.5, 0)
    CHECK(n.cwiseAbs().maxCoeff() == Approx(1.0f));
    CHECK(n.dot(p - Vec3f(0.0f, 1.5f, 0.0f)) > 0.0f);
  }
}

TEST_CASE("glb writer: textures are PNGs in the BIN chunk with a REPEAT sampler", "[scene]") {
  const TriangleMesh quad = test::make_textured_quad(2.0f, Vec3f(0, 1, -3), 4);
  const test::GlbFile glb = test::parse_glb(encode_glb(quad));
  const json& gltf = glb.json;
  REQUIRE(gltf["images"].size() == 1);
  CHECK(gltf["images"][0]["mimeType"] == "image/png");
  CHECK(gltf["images"][0].contains("bufferView"));
  CHECK_FALSE(gltf["images"][0].contains("uri"));
  REQUIRE(gltf["textures"].size() == 1);
  CHECK(gltf["textures"][0] == json{{"source", 0}, {"sampler", 0}});
  CHECK(gltf["samplers"][0]["wrapS"] == 10497);
  CHECK(gltf["samplers"][0]["wrapT"] == 10497);
  CHECK(gltf["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] == json{{"index", 0}});
  CHECK(gltf["meshes"][0]["primitives"][0]["attributes"].contains("TEXCOORD_0"));

  // the image and the UVs come back as given (glTF convention, no flip)
  const TriangleMesh back = test::glb_to_mesh(glb);
  REQUIRE(back.textures.size() == 1);
  CHECK(back.textures[0].image == test::make_checker_image(4));
  CHECK(back.materials[0].texture == 0);
  CHECK(back.uvs == quad.uvs);
  CHECK(back.positions_m == quad.positions_m);
}

TEST_CASE("glb writer: write_textures = false drops images and UVs", "[scene]") {
  GlbWriteOptions options;
  options.write_textures = false;
  const test::GlbFile glb = test::parse_glb(encode_glb(test::make_textured_quad(), options));
  CHECK_FALSE(glb.json.contains("images"));
  CHECK_FALSE(glb.json.contains("textures"));
  CHECK_FALSE(glb.json.contains("samplers"));
  CHECK_FALSE(glb.json["materials"][0]["pbrMetallicRoughness"].contains("baseColorTexture"));
  CHECK_FALSE(glb.json["meshes"][0]["primitives"][0]["attributes"].contains("TEXCOORD_0"));
}

TEST_CASE("glb writer: an empty mesh is a valid glb without meshes", "[scene]") {
  const test::GlbFile glb = test::parse_glb(encode_glb(TriangleMesh{}));
  CHECK(glb.bin.empty());
  CHECK_FALSE(glb.json.contains("meshes"));
  CHECK_FALSE(glb.json.contains("buffers"));
  CHECK(glb.json["scenes"].size() == 1);
}

TEST_CASE("glb writer: errors name the mesh or the file", "[scene]") {
  TriangleMesh bad = test::make_textured_quad();
  bad.indices.push_back(99);
  bad.indices.push_back(0);
  bad.indices.push_back(1);
  CHECK_THROWS_WITH(encode_glb(bad), "glb writer: index 99 past the vertex count 4");
  TriangleMesh no_image = test::make_textured_quad();
  no_image.textures[0].image = RgbImage();
  CHECK_THROWS_WITH(encode_glb(no_image), "glb writer: texture 0 ('checker') has no image");

  const test::TempDir dir;
  const std::string path = dir.path("missing/dir/scene.glb");
  CHECK_THROWS_WITH(write_glb(path, test::make_textured_quad()), path + ": cannot write file");
  write_glb(dir.path("quad.glb"), test::make_textured_quad());
  CHECK(test::read_file_bytes(dir.path("quad.glb")) == encode_glb(test::make_textured_quad()));
}

}  // namespace stegnav::scene
