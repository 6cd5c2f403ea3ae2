#pragma once
// The appearance feature as a choice: an AppearanceEncoder turns an instance
// crop (or a whole reference image) into a unit-length feature compared by
// cosine_similarity. Two exist: PixelAppearanceEncoder (compute_appearance,
// the default) and ClipEncoder (clip_encoder.hpp, an ONNX image encoder);
// appearance_encoder_config.hpp picks one from a config. Features of
// different encoders are not comparable.
#include <string>

#include "stegnav/perception/appearance.hpp"

namespace stegnav::perception {

class AppearanceEncoder {
 public:
  virtual ~AppearanceEncoder() = default;
  // The feature of `box` of `rgb`; when `mask` is given (cropped to the box,
  // see Mask) only its non-zero pixels count. The box is clipped to the
  // image. Not necessarily thread-safe: one encoder a worker.
  virtual AppearanceFeature encode(const RgbImage& rgb, const Box2i& box, const Mask* mask) = 0;
  // The feature of a whole image (e.g. a goal's reference image).
  AppearanceFeature encode_image(const RgbImage& rgb) {
    return encode(rgb, Box2i{0, 0, rgb.width(), rgb.height()}, nullptr);
  }
  // Values a feature ("pixels": AppearanceConfig::size()).
  virtual int feature_size() const = 0;
  // "pixels" or "clip", as the config names it.
  virtual std::string name() const = 0;
};

// compute_appearance behind the interface; thread-safe.
class PixelAppearanceEncoder final : public AppearanceEncoder {
 public:
  explicit PixelAppearanceEncoder(AppearanceConfig config = {});
  AppearanceFeature encode(const RgbImage& rgb, const Box2i& box, const Mask* mask) override;
  int feature_size() const override { return config_.size(); }
  std::string name() const override { return "pixels"; }
  const AppearanceConfig& config() const { return config_; }

 private:
  AppearanceConfig config_;
};

}  // namespace stegnav::perception
