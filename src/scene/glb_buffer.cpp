#include <nlohmann/json.hpp>

#include "glb_buffer.hpp"

#include <cstring>

#include "stegnav/core/error.hpp"

namespace stegnav::scene {
namespace {

std::uint32_t float_bits(float value) {
  std::uint32_t bits = 0;
  std::memcpy(&bits, &value, sizeof(bits));
  return bits;
}

}  // namespace

void GlbBuffer::append_u32(std::uint32_t value) {
  for (int shift = 0; shift < 32; shift += 8) bytes_.push_back(static_cast<std::uint8_t>(value >> shift));
}

int GlbBuffer::add_view(const std::uint8_t* data, size_t size, int target) {
  const size_t offset = bytes_.size();
  bytes_.insert(bytes_.end(), data, data + size);
  while (bytes_.size() % 4 != 0) bytes_.push_back(0);
  nlohmann::json view = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", size}};
  if (target != 0) view["target"] = target;
  views_.push_back(std::move(view));
  return static_cast<int>(views_.size()) - 1;
}

int GlbBuffer::add_float_accessor(const float* values, size_t count, int components,
                                  const char* type) {
  STEGNAV_CHECK(count > 0, "glTF accessors must not be empty");
  // the view's bytes, converted to little-endian one float at a time
  const size_t offset = bytes_.size();
  for (size_t i = 0; i < count * components; ++i) append_u32(float_bits(values[i]));
  const size_t size = bytes_.size() - offset;
  views_.push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", size},
                    {"target", gltf::kArrayBuffer}});
  accessors_.push_back({{"bufferView", views_.size() - 1}, {"componentType", gltf::kFloat},
                        {"count", count}, {"type", type}});
  return static_cast<int>(accessors_.size()) - 1;
}

int GlbBuffer::add_vec2(const std::vector<Vec2f>& values) {
  return add_float_accessor(values.empty() ? nullptr : values[0].data(), values.size(), 2, "VEC2");
}

int GlbBuffer::add_vec3(const std::vector<Vec3f>& values) {
  return add_float_accessor(values.empty() ? nullptr : values[0].data(), values.size(), 3, "VEC3");
}

int GlbBuffer::add_rgb_as_rgba(const std::vector<Vec3f>& colors) {
  std::vector<float> rgba;
  rgba.reserve(4 * colors.size());
  for (const Vec3f& c : colors) rgba.insert(rgba.end(), {c.x(), c.y(), c.z(), 1.0f});
  return add_float_accessor(rgba.data(), colors.size(), 4, "VEC4");
}

int GlbBuffer::add_vec3_with_bounds(const std::vector<Vec3f>& values) {
  const int accessor = add_vec3(values);
  Vec3f low = values[0], high = values[0];
  for (const Vec3f& v : values) {
    low = low.cwiseMin(v);
    high = high.cwiseMax(v);
  }
  accessors_[accessor]["min"] = {low.x(), low.y(), low.z()};
  accessors_[accessor]["max"] = {high.x(), high.y(), high.z()};
  return accessor;
}

int GlbBuffer::add_indices(const std::vector<std::uint32_t>& values) {
  STEGNAV_CHECK(!values.empty(), "glTF accessors must not be empty");
  const size_t offset = bytes_.size();
  for (std::uint32_t value : values) append_u32(value);
  views_.push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes_.size() - offset},
                    {"target", gltf::kElementArrayBuffer}});
  accessors_.push_back({{"bufferView", views_.size() - 1}, {"componentType", gltf::kUnsignedInt},
                        {"count", values.size()}, {"type", "SCALAR"}});
  return static_cast<int>(accessors_.size()) - 1;
}

}  // namespace stegnav::scene
