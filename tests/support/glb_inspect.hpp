#pragma once
// Reading back what scene::write_glb wrote, strictly and without assimp, so
// the scene stage's tests can check the file structurally.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "stegnav/core/mesh.hpp"

namespace stegnav::test {

struct GlbFile {
  std::uint32_t version = 0;       // header version (2)
  std::uint32_t length = 0;        // header total length (in bytes)
  std::uint32_t json_chunk_length = 0;  // JSON chunk length as stored (padding included)
  nlohmann::json json;             // the parsed JSON chunk
  std::vector<std::uint8_t> bin;   // the BIN chunk (padding included), empty when absent
};

std::vector<std::uint8_t> read_file_bytes(const std::string& path);

// Parses the container. Throws stegnav::Error (prefixed by `what`) unless the
// magic is "glTF", the stored length is the byte count, the first chunk is
// JSON, an optional second chunk is BIN, both lengths are multiples of 4 and
// nothing follows them.
GlbFile parse_glb(const std::vector<std::uint8_t>& bytes, const std::string& what = "glb");

// An accessor's values: FLOAT components (count * components), or
// UNSIGNED_INT scalars. Throws for another component type, a byteStride, or a
// view past the BIN chunk.
std::vector<float> accessor_floats(const GlbFile& glb, int accessor);
std::vector<std::uint32_t> accessor_indices(const GlbFile& glb, int accessor);

// All primitives of mesh 0 concatenated (in primitive order) into one
// TriangleMesh: positions, UVs and COLOR_0 (its RGB) as stored (no V flip), materials'
// base colours and texture indices, embedded PNG textures decoded. Throws when
// some primitives have UVs or colours and others not.
TriangleMesh glb_to_mesh(const GlbFile& glb);

}  // namespace stegnav::test
