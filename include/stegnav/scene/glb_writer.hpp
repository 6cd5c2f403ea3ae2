#pragma once
// Writes a TriangleMesh as a binary glTF 2.0 file (.glb): one node (identity
// transform) holding one mesh with one primitive per material used (materials
// in index order, triangles in mesh order). Each primitive keeps only the
// vertices its triangles use and has POSITION (with min/max), NORMAL
// (area-weighted vertex normals of the primitive's triangles), TEXCOORD_0 and
// COLOR_0 (FLOAT VEC4, alpha 1) when present, and UNSIGNED_INT indices. Materials are
// PBR with baseColorFactor = base_color (alpha 1), metallic 0, roughness 1;
// textures are PNGs embedded in the binary chunk, sampled with REPEAT wrap.
// Output is byte-deterministic: the same mesh always gives the same bytes.
//
// UV convention: TriangleMesh uvs are written as they are, in glTF's
// convention: uv (0, 0) is the top-left of the image, v grows downwards
// (v = 0 is the image's top row). assimp's glTF importer flips v on import
// (v' = 1 - v, OpenGL's bottom-left origin) unless aiProcess_FlipUVs is
// given; a loader that wants TriangleMesh uvs back unchanged must pass
// aiProcess_FlipUVs (or flip v itself).
#include <string>
#include <vector>

#include "stegnav/core/mesh.hpp"

namespace stegnav::scene {

struct GlbWriteOptions {
  bool write_vertex_colors = true;  // COLOR_0 when the mesh has colours (the semantic mesh needs it)
  // TEXCOORD_0, embedded images and materials' baseColorTexture, when the mesh
  // has uvs (without uvs no texture is written, as glTF could not sample it)
  bool write_textures = true;
};

// Throws stegnav::Error for an invalid mesh (TriangleMesh::validate) or a
// texture without an image.
std::vector<std::uint8_t> encode_glb(const TriangleMesh& mesh, const GlbWriteOptions& options = {});
// Throws stegnav::Error naming the file when it cannot be written.
void write_glb(const std::string& path, const TriangleMesh& mesh, const GlbWriteOptions& options = {});

}  // namespace stegnav::scene
