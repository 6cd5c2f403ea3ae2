#include "stegnav/perception/appearance_encoder.hpp"

namespace stegnav::perception {

PixelAppearanceEncoder::PixelAppearanceEncoder(AppearanceConfig config) : config_(config) {
  // a bad config fails here, not at the first crop
  compute_appearance(RgbImage(1, 1), config_);
}

AppearanceFeature PixelAppearanceEncoder::encode(const RgbImage& rgb, const Box2i& box, const Mask* mask) {
  return compute_appearance(rgb, box, mask, config_);
}

}  // namespace stegnav::perception
