#pragma once
// A dense, row-major image with interleaved channels.
#include <cstdint>
#include <vector>

#include "stegnav/core/error.hpp"

namespace stegnav {

template <typename T, int Channels>
class Image {
 public:
  using value_type = T;
  static constexpr int kChannels = Channels;

  Image() = default;
  Image(int width_px, int height_px, T fill = T{})
      : width_(width_px), height_(height_px),
        data_(static_cast<size_t>(width_px) * height_px * Channels, fill) {
    STEGNAV_CHECK(width_px >= 0 && height_px >= 0, "negative image size");
  }

  int width() const { return width_; }
  int height() const { return height_; }
  bool empty() const { return data_.empty(); }
  size_t pixel_count() const { return static_cast<size_t>(width_) * height_; }

  T* data() { return data_.data(); }
  const T* data() const { return data_.data(); }
  T* pixel(int x, int y) { return data_.data() + (static_cast<size_t>(y) * width_ + x) * Channels; }
  const T* pixel(int x, int y) const {
    return data_.data() + (static_cast<size_t>(y) * width_ + x) * Channels;
  }
  T& at(int x, int y, int c = 0) { return pixel(x, y)[c]; }
  const T& at(int x, int y, int c = 0) const { return pixel(x, y)[c]; }

  const std::vector<T>& values() const { return data_; }
  bool operator==(const Image& other) const {
    return width_ == other.width_ && height_ == other.height_ && data_ == other.data_;
  }

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<T> data_;
};

using RgbImage = Image<std::uint8_t, 3>;      // sRGB colour, 8 bits a channel
using DepthImage = Image<float, 1>;           // z-depth (in metres); 0 = no hit
using InstanceImage = Image<std::uint32_t, 1>;  // semantic instance id; 0 = none

}  // namespace stegnav
