// Loading triangle meshes with assimp into the project's TriangleMesh.
#include <assimp/Importer.hpp>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>

#include "stegnav/core/image_io.hpp"
#include "stegnav/core/log.hpp"
#include "stegnav/sim/scene_loader.hpp"

namespace stegnav::sim {
namespace {

namespace fs = std::filesystem;

constexpr std::array<const char*, 4> kSupportedExtensions = {".glb", ".gltf", ".obj", ".ply"};

// A .glb must start with glTF's binary header (magic "glTF", version,
// total length); checked here because assimp, given a truncated or garbage
// .glb, falls back to its other readers and reports their confusion
// ("OBJ: Invalid face index", "No suitable reader found").
void check_glb_header(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char header[12] = {};
  in.read(reinterpret_cast<char*>(header), sizeof(header));
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path, ec);
  if (in.gcount() < static_cast<std::streamsize>(sizeof(header)) || std::memcmp(header, "glTF", 4) != 0) {
    throw Error(cat(path, ": cannot load mesh: not a GLB file (no glTF binary header; the file has ", size,
                    " bytes)"));
  }
  const std::uint32_t declared = static_cast<std::uint32_t>(header[8]) | static_cast<std::uint32_t>(header[9]) << 8 |
                                 static_cast<std::uint32_t>(header[10]) << 16 |
                                 static_cast<std::uint32_t>(header[11]) << 24;
  if (!ec && declared > size) {
    throw Error(cat(path, ": cannot load mesh: truncated GLB file (its header declares ", declared,
                    " bytes, the file has ", size, ")"));
  }
}

void check_readable(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw Error(cat(path, ": cannot open file (missing or not a file)"));
  std::string extension = fs::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), ::tolower);
  if (std::find(kSupportedExtensions.begin(), kSupportedExtensions.end(), extension) ==
      kSupportedExtensions.end()) {
    throw Error(cat(path, ": unsupported mesh format '", extension, "' (supported: .glb .gltf .obj .ply)"));
  }
  if (extension == ".glb") check_glb_header(path);
}

// RGB8 image from an assimp texture: compressed bytes (PNG, JPEG) or raw BGRA texels.
RgbImage image_from_embedded(const aiTexture& texture, const std::string& what) {
  if (texture.mHeight == 0) {
    return decode_rgb_image(reinterpret_cast<const std::uint8_t*>(texture.pcData), texture.mWidth, what);
  }
  RgbImage image(static_cast<int>(texture.mWidth), static_cast<int>(texture.mHeight));
  for (unsigned y = 0; y < texture.mHeight; ++y) {
    for (unsigned x = 0; x < texture.mWidth; ++x) {
      const aiTexel& texel = texture.pcData[y * texture.mWidth + x];
      std::uint8_t* pixel = image.pixel(static_cast<int>(x), static_cast<int>(y));
      pixel[0] = texel.r;
      pixel[1] = texel.g;
      pixel[2] = texel.b;
    }
  }
  return image;
}

class MaterialReader {
 public:
  MaterialReader(const aiScene& scene, const std::string& mesh_path, bool load_textures, TriangleMesh* out)
      : scene_(scene), mesh_path_(mesh_path), load_textures_(load_textures), out_(out) {}

  Material read(const aiMaterial& source) {
    Material material;
    aiString name;
    if (source.Get(AI_MATKEY_NAME, name) == AI_SUCCESS) material.name = name.C_Str();
    aiColor4D color(1.0f, 1.0f, 1.0f, 1.0f);
    if (source.Get(AI_MATKEY_BASE_COLOR, color) == AI_SUCCESS ||
        source.Get(AI_MATKEY_COLOR_DIFFUSE, color) == AI_SUCCESS) {
      material.base_color = Vec3f(color.r, color.g, color.b).cwiseMax(0.0f).cwiseMin(1.0f);
    }
    if (load_textures_) material.texture = texture_index(source);
    return material;
  }

 private:
  int texture_index(const aiMaterial& source) {
    aiString path;
    if (source.GetTexture(aiTextureType_BASE_COLOR, 0, &path) != AI_SUCCESS &&
        source.GetTexture(aiTextureType_DIFFUSE, 0, &path) != AI_SUCCESS) {
      return -1;
    }
    const std::string key = path.C_Str();
    auto known = by_path_.find(key);
    if (known != by_path_.end()) return known->second;

    Texture texture;
    texture.name = key;
    try {
      if (const aiTexture* embedded = scene_.GetEmbeddedTexture(key.c_str())) {
        texture.image = image_from_embedded(*embedded, cat(mesh_path_, ": texture ", key));
      } else {
        const fs::path file = fs::path(mesh_path_).parent_path() / key;
        texture.image = read_rgb_image(file.string());
      }
    } catch (const Error& e) {
      // a missing texture degrades the colour, not the geometry: keep going
      log_warn(mesh_path_, ": texture '", key, "' skipped: ", e.what());
      by_path_[key] = -1;
      return -1;
    }
    out_->textures.push_back(std::move(texture));
    const int index = static_cast<int>(out_->textures.size()) - 1;
    by_path_[key] = index;
    return index;
  }

  const aiScene& scene_;
  const std::string& mesh_path_;
  bool load_textures_;
  TriangleMesh* out_;
  std::map<std::string, int> by_path_;
};

void append_mesh(const aiMesh& source, std::uint32_t material, TriangleMesh* out) {
  const auto first = static_cast<std::uint32_t>(out->positions_m.size());
  const bool has_uv = source.HasTextureCoords(0);
  const bool has_color = source.HasVertexColors(0);
  for (unsigned i = 0; i < source.mNumVertices; ++i) {
    const aiVector3D& p = source.mVertices[i];
    out->positions_m.emplace_back(p.x, p.y, p.z);
    const aiVector3D uv = has_uv ? source.mTextureCoords[0][i] : aiVector3D(0.0f, 0.0f, 0.0f);
    out->uvs.emplace_back(uv.x, uv.y);
    const aiColor4D c = has_color ? source.mColors[0][i] : aiColor4D(1.0f, 1.0f, 1.0f, 1.0f);
    out->colors.emplace_back(c.r, c.g, c.b);
  }
  for (unsigned f = 0; f < source.mNumFaces; ++f) {
    const aiFace& face = source.mFaces[f];
    if (face.mNumIndices != 3) continue;  // points and lines carry no surface
    for (int k = 0; k < 3; ++k) out->indices.push_back(first + face.mIndices[k]);
    out->triangle_material.push_back(material);
  }
}

bool all_finite(const TriangleMesh& mesh) {
  return std::all_of(mesh.positions_m.begin(), mesh.positions_m.end(),
                     [](const Vec3f& p) { return p.allFinite(); });
}

}  // namespace

TriangleMesh load_mesh(const std::string& path, bool load_textures) {
  check_readable(path);
  Assimp::Importer importer;
  // FlipUVs gives every format glTF's convention: uv (0, 0) is the image's top-left.
  const unsigned flags = aiProcess_Triangulate | aiProcess_PreTransformVertices | aiProcess_SortByPType |
                         aiProcess_FlipUVs | aiProcess_ValidateDataStructure;
  const aiScene* scene = importer.ReadFile(path, flags);
  if (scene == nullptr || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0) {
    throw Error(cat(path, ": cannot load mesh: ", importer.GetErrorString()));
  }

  TriangleMesh mesh;
  MaterialReader materials(*scene, path, load_textures, &mesh);
  for (unsigned m = 0; m < scene->mNumMaterials; ++m) mesh.materials.push_back(materials.read(*scene->mMaterials[m]));
  if (mesh.materials.empty()) mesh.materials.push_back(Material{"default", Vec3f::Ones(), -1});
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
    const aiMesh& source = *scene->mMeshes[i];
    const std::uint32_t material = std::min<std::uint32_t>(source.mMaterialIndex,
                                                           static_cast<std::uint32_t>(mesh.materials.size() - 1));
    append_mesh(source, material, &mesh);
  }
  if (mesh.triangle_count() == 0) throw Error(cat(path, ": mesh has no triangles"));
  if (!all_finite(mesh)) throw Error(cat(path, ": mesh has non-finite vertex positions"));
  mesh.validate(path);
  return mesh;
}

}  // namespace stegnav::sim
