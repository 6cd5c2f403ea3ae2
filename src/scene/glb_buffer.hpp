#pragma once
// Private to src/scene: the binary chunk of a glb under construction, with the
// glTF bufferViews and accessors that describe it.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <vector>

#include "stegnav/core/geometry.hpp"

namespace stegnav::scene {

// glTF enumerations used by the writer.
namespace gltf {
constexpr int kUnsignedInt = 5125;
constexpr int kFloat = 5126;
constexpr int kArrayBuffer = 34962;
constexpr int kElementArrayBuffer = 34963;
constexpr int kTriangles = 4;
constexpr int kLinear = 9729;
constexpr int kLinearMipmapLinear = 9987;
constexpr int kRepeat = 10497;
}  // namespace gltf

class GlbBuffer {
 public:
  // Appends raw bytes as one bufferView, zero-padded to 4 bytes; `target` is
  // gltf::kArrayBuffer, gltf::kElementArrayBuffer or 0 (none, e.g. an image).
  int add_view(const std::uint8_t* data, size_t size, int target);

  // One accessor (and its bufferView) per attribute or index array. Values are
  // stored little-endian whatever the host.
  int add_vec2(const std::vector<Vec2f>& values);
  int add_vec3(const std::vector<Vec3f>& values);
  // RGB colours as VEC4 with alpha 1 (importers default a missing alpha to 0).
  int add_rgb_as_rgba(const std::vector<Vec3f>& colors);
  // As add_vec3, with the component-wise min and max that POSITION requires.
  int add_vec3_with_bounds(const std::vector<Vec3f>& values);
  int add_indices(const std::vector<std::uint32_t>& values);

  const std::vector<std::uint8_t>& bytes() const { return bytes_; }
  const nlohmann::json& views() const { return views_; }
  const nlohmann::json& accessors() const { return accessors_; }

 private:
  int add_float_accessor(const float* values, size_t count, int components, const char* type);
  void append_u32(std::uint32_t value);

  std::vector<std::uint8_t> bytes_;
  nlohmann::json views_ = nlohmann::json::array();
  nlohmann::json accessors_ = nlohmann::json::array();
};

}  // namespace stegnav::scene
