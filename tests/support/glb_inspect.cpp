#include "support/glb_inspect.hpp"

#include <cstring>
#include <fstream>
#include <iterator>

#include <nlohmann/json.hpp>

#include "stegnav/core/error.hpp"
#include "stegnav/core/image_io.hpp"

namespace stegnav::test {
namespace {

using nlohmann::json;

constexpr std::uint32_t kMagic = 0x46546C67;      // "glTF"
constexpr std::uint32_t kChunkJson = 0x4E4F534A;  // "JSON"
constexpr std::uint32_t kChunkBin = 0x004E4942;   // "BIN\0"
constexpr int kFloat = 5126;
constexpr int kUnsignedInt = 5125;

std::uint32_t u32_at(const std::vector<std::uint8_t>& bytes, size_t offset) {
  return static_cast<std::uint32_t>(bytes[offset]) | (static_cast<std::uint32_t>(bytes[offset + 1]) << 8) |
         (static_cast<std::uint32_t>(bytes[offset + 2]) << 16) |
         (static_cast<std::uint32_t>(bytes[offset + 3]) << 24);
}

int components_of(const std::string& type) {
  if (type == "SCALAR") return 1;
  if (type == "VEC2") return 2;
  if (type == "VEC3") return 3;
  if (type == "VEC4") return 4;
  throw Error(cat("glb: unsupported accessor type ", type));
}

// The accessor's bytes in the BIN chunk, after checking its type.
const std::uint8_t* accessor_data(const GlbFile& glb, int index, int component_type, size_t* values) {
  const json& accessor = glb.json.at("accessors").at(index);
  if (accessor.at("componentType").get<int>() != component_type) {
    throw Error(cat("glb: accessor ", index, " has component type ", accessor.at("componentType")));
  }
  const json& view = glb.json.at("bufferViews").at(accessor.at("bufferView").get<int>());
  if (view.contains("byteStride")) throw Error(cat("glb: accessor ", index, " is interleaved"));
  *values = accessor.at("count").get<size_t>() * components_of(accessor.at("type"));
  const size_t offset = view.value("byteOffset", size_t{0}) + accessor.value("byteOffset", size_t{0});
  if (offset + *values * 4 > view.value("byteOffset", size_t{0}) + view.at("byteLength").get<size_t>() ||
      offset + *values * 4 > glb.bin.size()) {
    throw Error(cat("glb: accessor ", index, " runs past its view"));
  }
  return glb.bin.data() + offset;
}

// Appends the accessor's values as T (Vec2f or Vec3f), dropping components
// past T's size (a VEC4 colour's alpha).
template <typename T>
void append_vectors(const GlbFile& glb, int accessor, std::vector<T>* out) {
  const std::vector<float> values = accessor_floats(glb, accessor);
  const int stride = components_of(glb.json.at("accessors").at(accessor).at("type"));
  if (stride < T::RowsAtCompileTime) throw Error(cat("glb: accessor ", accessor, " has too few components"));
  for (size_t i = 0; i + stride <= values.size(); i += stride) {
    T v;
    for (int c = 0; c < T::RowsAtCompileTime; ++c) v[c] = values[i + c];
    out->push_back(v);
  }
}

// Appends one primitive's vertices and triangles to *mesh.
void append_primitive(const GlbFile& glb, const json& primitive, TriangleMesh* mesh) {
  const json& attributes = primitive.at("attributes");
  const auto first = static_cast<std::uint32_t>(mesh->positions_m.size());
  append_vectors(glb, attributes.at("POSITION"), &mesh->positions_m);
  const size_t added = mesh->positions_m.size() - first;
  if (attributes.contains("TEXCOORD_0")) {
    append_vectors(glb, attributes.at("TEXCOORD_0"), &mesh->uvs);
  }
  if (attributes.contains("COLOR_0")) {
    append_vectors(glb, attributes.at("COLOR_0"), &mesh->colors);
  }
  if ((!mesh->uvs.empty() && mesh->uvs.size() != first + added) ||
      (!mesh->colors.empty() && mesh->colors.size() != first + added)) {
    throw Error("glb: primitives differ in their attributes");
  }
  const std::vector<std::uint32_t> indices = accessor_indices(glb, primitive.at("indices"));
  for (std::uint32_t index : indices) mesh->indices.push_back(first + index);
  mesh->triangle_material.insert(mesh->triangle_material.end(), indices.size() / 3,
                                 primitive.at("material").get<std::uint32_t>());
}

void read_materials(const GlbFile& glb, TriangleMesh* mesh) {
  for (const json& material : glb.json.value("materials", json::array())) {
    Material out;
    out.name = material.value("name", "");
    const json& pbr = material.at("pbrMetallicRoughness");
    const json& factor = pbr.at("baseColorFactor");
    out.base_color = Vec3f(factor[0].get<float>(), factor[1].get<float>(), factor[2].get<float>());
    if (pbr.contains("baseColorTexture")) out.texture = pbr.at("baseColorTexture").at("index").get<int>();
    mesh->materials.push_back(out);
  }
  for (const json& texture : glb.json.value("textures", json::array())) {
    const json& image = glb.json.at("images").at(texture.at("source").get<int>());
    const json& view = glb.json.at("bufferViews").at(image.at("bufferView").get<int>());
    const size_t offset = view.value("byteOffset", size_t{0});
    const size_t length = view.at("byteLength").get<size_t>();
    if (offset + length > glb.bin.size()) throw Error("glb: image runs past the BIN chunk");
    mesh->textures.push_back(Texture{image.value("name", ""),
                                     decode_rgb_image(glb.bin.data() + offset, length, "glb image")});
  }
}

}  // namespace

std::vector<std::uint8_t> read_file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(cat(path, ": cannot open file"));
  return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

GlbFile parse_glb(const std::vector<std::uint8_t>& bytes, const std::string& what) {
  if (bytes.size() < 20) throw Error(cat(what, ": too short for a glb (", bytes.size(), " bytes)"));
  if (u32_at(bytes, 0) != kMagic) throw Error(cat(what, ": magic is not \"glTF\""));
  GlbFile glb;
  glb.version = u32_at(bytes, 4);
  glb.length = u32_at(bytes, 8);
  if (glb.length != bytes.size()) {
    throw Error(cat(what, ": header length ", glb.length, " but ", bytes.size(), " bytes"));
  }
  // chunk 0: JSON
  glb.json_chunk_length = u32_at(bytes, 12);
  if (u32_at(bytes, 16) != kChunkJson) throw Error(cat(what, ": first chunk is not JSON"));
  const size_t json_end = 20 + size_t{glb.json_chunk_length};
  if (glb.json_chunk_length % 4 != 0 || json_end > bytes.size()) {
    throw Error(cat(what, ": bad JSON chunk length ", glb.json_chunk_length));
  }
  glb.json = json::parse(bytes.begin() + 20, bytes.begin() + static_cast<std::ptrdiff_t>(json_end));
  if (json_end == bytes.size()) return glb;
  // chunk 1: BIN, and nothing after it
  if (json_end + 8 > bytes.size() || u32_at(bytes, json_end + 4) != kChunkBin) {
    throw Error(cat(what, ": second chunk is not BIN"));
  }
  const std::uint32_t bin_length = u32_at(bytes, json_end);
  if (bin_length % 4 != 0 || json_end + 8 + bin_length != bytes.size()) {
    throw Error(cat(what, ": bad BIN chunk length ", bin_length));
  }
  glb.bin.assign(bytes.begin() + static_cast<std::ptrdiff_t>(json_end + 8), bytes.end());
  return glb;
}

std::vector<float> accessor_floats(const GlbFile& glb, int accessor) {
  size_t count = 0;
  const std::uint8_t* data = accessor_data(glb, accessor, kFloat, &count);
  std::vector<float> values(count);
  for (size_t i = 0; i < count; ++i) {
    const std::uint32_t bits = u32_at(glb.bin, static_cast<size_t>(data - glb.bin.data()) + 4 * i);
    std::memcpy(&values[i], &bits, sizeof(bits));
  }
  return values;
}

std::vector<std::uint32_t> accessor_indices(const GlbFile& glb, int accessor) {
  size_t count = 0;
  const std::uint8_t* data = accessor_data(glb, accessor, kUnsignedInt, &count);
  std::vector<std::uint32_t> values(count);
  for (size_t i = 0; i < count; ++i) {
    values[i] = u32_at(glb.bin, static_cast<size_t>(data - glb.bin.data()) + 4 * i);
  }
  return values;
}

TriangleMesh glb_to_mesh(const GlbFile& glb) {
  TriangleMesh mesh;
  read_materials(glb, &mesh);
  if (!glb.json.contains("meshes")) return mesh;
  for (const json& primitive : glb.json["meshes"].at(0).at("primitives")) {
    append_primitive(glb, primitive, &mesh);
  }
  return mesh;
}

}  // namespace stegnav::test
