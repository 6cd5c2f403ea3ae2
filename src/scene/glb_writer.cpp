#include "stegnav/scene/glb_writer.hpp"

#include <nlohmann/json.hpp>

#include <fstream>

#include "glb_buffer.hpp"
#include "stegnav/core/error.hpp"
#include "stegnav/core/image_io.hpp"

namespace stegnav::scene {
namespace {

using nlohmann::json;

constexpr std::uint32_t kGlbMagic = 0x46546C67;      // "glTF"
constexpr std::uint32_t kGlbVersion = 2;
constexpr std::uint32_t kChunkJson = 0x4E4F534A;     // "JSON"
constexpr std::uint32_t kChunkBin = 0x004E4942;      // "BIN\0"
constexpr std::uint32_t kNoVertex = 0xFFFFFFFFu;

// The triangles of one material, with only the vertices they use.
struct Primitive {
  std::uint32_t material = 0;
  std::vector<std::uint32_t> mesh_vertex;  // primitive vertex -> mesh vertex
  std::vector<std::uint32_t> indices;      // three per triangle, into mesh_vertex
};

// Groups triangles by material (materials in index order, triangles in mesh
// order), skipping unused materials.
std::vector<Primitive> group_by_material(const TriangleMesh& mesh) {
  std::vector<std::vector<std::uint32_t>> triangles_of(mesh.materials.size());
  for (size_t t = 0; t < mesh.triangle_count(); ++t) {
    triangles_of[mesh.triangle_material[t]].push_back(static_cast<std::uint32_t>(t));
  }
  std::vector<Primitive> primitives;
  std::vector<std::uint32_t> local(mesh.vertex_count(), kNoVertex);
  for (size_t m = 0; m < triangles_of.size(); ++m) {
    if (triangles_of[m].empty()) continue;
    Primitive primitive;
    primitive.material = static_cast<std::uint32_t>(m);
    for (std::uint32_t t : triangles_of[m]) {
      for (int corner = 0; corner < 3; ++corner) {
        const std::uint32_t v = mesh.indices[3 * t + corner];
        if (local[v] == kNoVertex) {
          local[v] = static_cast<std::uint32_t>(primitive.mesh_vertex.size());
          primitive.mesh_vertex.push_back(v);
        }
        primitive.indices.push_back(local[v]);
      }
    }
    // reset only what this primitive touched
    for (std::uint32_t v : primitive.mesh_vertex) local[v] = kNoVertex;
    primitives.push_back(std::move(primitive));
  }
  return primitives;
}

template <typename T>
std::vector<T> gather(const std::vector<T>& values, const std::vector<std::uint32_t>& which) {
  std::vector<T> out;
  out.reserve(which.size());
  for (std::uint32_t i : which) out.push_back(values[i]);
  return out;
}

// Area-weighted vertex normals (unit length; +y for unused or degenerate vertices).
std::vector<Vec3f> vertex_normals(const std::vector<Vec3f>& positions,
                                  const std::vector<std::uint32_t>& indices) {
  std::vector<Vec3f> normals(positions.size(), Vec3f::Zero());
  for (size_t i = 0; i + 2 < indices.size(); i += 3) {
    const Vec3f& a = positions[indices[i]];
    const Vec3f weighted = (positions[indices[i + 1]] - a).cross(positions[indices[i + 2]] - a);
    for (int corner = 0; corner < 3; ++corner) normals[indices[i + corner]] += weighted;
  }
  for (Vec3f& n : normals) {
    const float length = n.norm();
    n = length > 0.0f ? Vec3f(n / length) : Vec3f::UnitY();
  }
  return normals;
}

json primitive_json(const TriangleMesh& mesh, const Primitive& primitive, bool textured,
                    bool colored, GlbBuffer* buffer) {
  const std::vector<Vec3f> positions = gather(mesh.positions_m, primitive.mesh_vertex);
  json attributes;
  attributes["POSITION"] = buffer->add_vec3_with_bounds(positions);
  attributes["NORMAL"] = buffer->add_vec3(vertex_normals(positions, primitive.indices));
  if (textured) attributes["TEXCOORD_0"] = buffer->add_vec2(gather(mesh.uvs, primitive.mesh_vertex));
  if (colored) {
    attributes["COLOR_0"] = buffer->add_rgb_as_rgba(gather(mesh.colors, primitive.mesh_vertex));
  }
  return {{"attributes", attributes},
          {"indices", buffer->add_indices(primitive.indices)},
          {"material", primitive.material},
          {"mode", gltf::kTriangles}};
}

json material_json(const Material& material, bool textured) {
  json pbr = {{"baseColorFactor", {material.base_color.x(), material.base_color.y(),
                                   material.base_color.z(), 1.0}},
              {"metallicFactor", 0.0},
              {"roughnessFactor", 1.0}};
  if (textured && material.texture >= 0) pbr["baseColorTexture"] = {{"index", material.texture}};
  json out = {{"pbrMetallicRoughness", pbr}};
  if (!material.name.empty()) out["name"] = material.name;
  return out;
}

// images (PNG in the BIN chunk), one texture per image, one shared sampler.
void add_textures(const TriangleMesh& mesh, GlbBuffer* buffer, json* gltf) {
  if (mesh.textures.empty()) return;
  json images = json::array(), textures = json::array();
  for (size_t i = 0; i < mesh.textures.size(); ++i) {
    const Texture& texture = mesh.textures[i];
    if (texture.image.empty()) {
      throw Error(cat("glb writer: texture ", i, " ('", texture.name, "') has no image"));
    }
    const std::vector<std::uint8_t> png = encode_rgb_png(texture.image);
    json image = {{"bufferView", buffer->add_view(png.data(), png.size(), 0)},
                  {"mimeType", "image/png"}};
    if (!texture.name.empty()) image["name"] = texture.name;
    images.push_back(std::move(image));
    textures.push_back({{"source", i}, {"sampler", 0}});
  }
  (*gltf)["images"] = std::move(images);
  (*gltf)["textures"] = std::move(textures);
  (*gltf)["samplers"] = json::array({{{"magFilter", gltf::kLinear},
                                      {"minFilter", gltf::kLinearMipmapLinear},
                                      {"wrapS", gltf::kRepeat},
                                      {"wrapT", gltf::kRepeat}}});
}

void append_u32(std::uint32_t value, std::vector<std::uint8_t>* out) {
  for (int shift = 0; shift < 32; shift += 8) out->push_back(static_cast<std::uint8_t>(value >> shift));
}

// 12-byte header, the JSON chunk (space-padded), then the BIN chunk when
// there is binary data (already zero-padded by GlbBuffer).
std::vector<std::uint8_t> assemble(std::string text, const std::vector<std::uint8_t>& bin) {
  while (text.size() % 4 != 0) text += ' ';
  const size_t total = 12 + 8 + text.size() + (bin.empty() ? 0 : 8 + bin.size());
  STEGNAV_CHECK(total <= 0xFFFFFFFFu, "glb larger than 4 GiB");
  std::vector<std::uint8_t> out;
  out.reserve(total);
  append_u32(kGlbMagic, &out);
  append_u32(kGlbVersion, &out);
  append_u32(static_cast<std::uint32_t>(total), &out);
  append_u32(static_cast<std::uint32_t>(text.size()), &out);
  append_u32(kChunkJson, &out);
  out.insert(out.end(), text.begin(), text.end());
  if (!bin.empty()) {
    append_u32(static_cast<std::uint32_t>(bin.size()), &out);
    append_u32(kChunkBin, &out);
    out.insert(out.end(), bin.begin(), bin.end());
  }
  return out;
}

}  // namespace

std::vector<std::uint8_t> encode_glb(const TriangleMesh& mesh, const GlbWriteOptions& options) {
  mesh.validate("glb writer");
  const bool textured = options.write_textures && !mesh.uvs.empty();
  const bool colored = options.write_vertex_colors && !mesh.colors.empty();

  GlbBuffer buffer;
  json gltf = {{"asset", {{"version", "2.0"}, {"generator", "stegnav glb_writer"}}},
               {"scene", 0},
               {"scenes", json::array({json::object()})}};
  // one node holding one mesh, with one primitive per material used
  const std::vector<Primitive> groups = group_by_material(mesh);
  if (!groups.empty()) {
    json primitives = json::array();
    for (const Primitive& group : groups) {
      primitives.push_back(primitive_json(mesh, group, textured, colored, &buffer));
    }
    gltf["meshes"] = json::array({{{"primitives", primitives}}});
    gltf["nodes"] = json::array({{{"mesh", 0}}});
    gltf["scenes"][0]["nodes"] = json::array({0});
  }
  if (!mesh.materials.empty()) {
    json materials = json::array();
    for (const Material& material : mesh.materials) materials.push_back(material_json(material, textured));
    gltf["materials"] = std::move(materials);
  }
  if (textured) add_textures(mesh, &buffer, &gltf);

  if (!buffer.bytes().empty()) {
    gltf["buffers"] = json::array({{{"byteLength", buffer.bytes().size()}}});
    gltf["bufferViews"] = buffer.views();
    gltf["accessors"] = buffer.accessors();
  }
  return assemble(gltf.dump(-1, ' ', false, json::error_handler_t::replace), buffer.bytes());
}

void write_glb(const std::string& path, const TriangleMesh& mesh, const GlbWriteOptions& options) {
  const std::vector<std::uint8_t> bytes = encode_glb(mesh, options);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw Error(cat(path, ": cannot write file"));
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  out.flush();
  if (!out) throw Error(cat(path, ": cannot write file"));
}

}  // namespace stegnav::scene
