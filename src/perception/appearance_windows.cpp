// Window search of a reference image: where in a goal image an object's crop
// fits best (include/stegnav/perception/appearance.hpp).
#include <algorithm>
#include <cmath>

#include "stegnav/core/error.hpp"
#include "stegnav/perception/appearance.hpp"

namespace stegnav::perception {

std::vector<Box2i> search_windows(int width_px, int height_px, const WindowSearch& search) {
  STEGNAV_CHECK(search.overlap >= 0.0 && search.overlap < 1.0, "window overlap must be in [0, 1)");
  std::vector<Box2i> boxes;
  if (width_px <= 0 || height_px <= 0) return boxes;
  boxes.push_back(Box2i{0, 0, width_px, height_px});
  const int shorter = std::min(width_px, height_px);
  // start offsets so that windows of side `side` cover [0, extent) evenly
  const auto offsets = [&](int extent, int side, int stride) {
    std::vector<int> at;
    if (side >= extent) return std::vector<int>{0};
    const int count = static_cast<int>(std::ceil(static_cast<double>(extent - side) / stride)) + 1;
    for (int k = 0; k < count; ++k) {
      at.push_back(static_cast<int>(std::lround(static_cast<double>(k) * (extent - side) / (count - 1))));
    }
    return at;
  };
  for (double scale : search.scales) {
    STEGNAV_CHECK(scale > 0.0 && scale <= 1.0, "window scale must be in (0, 1]");
    const int side = std::max(1, static_cast<int>(std::lround(scale * shorter)));
    const int stride = std::max(1, static_cast<int>(std::lround(side * (1.0 - search.overlap))));
    for (int y : offsets(height_px, side, stride)) {
      for (int x : offsets(width_px, side, stride)) {
        boxes.push_back(Box2i{x, y, std::min(width_px, x + side), std::min(height_px, y + side)});
      }
    }
  }
  return boxes;
}

std::vector<AppearanceFeature> window_features(const RgbImage& rgb, const WindowSearch& search,
                                               const AppearanceConfig& config) {
  std::vector<AppearanceFeature> features;
  for (const Box2i& box : search_windows(rgb.width(), rgb.height(), search)) {
    features.push_back(compute_appearance(rgb, box, nullptr, config));
  }
  return features;
}

float best_window_similarity(const std::vector<AppearanceFeature>& windows, const AppearanceFeature& candidate) {
  float best = 0.0f;
  for (const AppearanceFeature& w : windows) best = std::max(best, cosine_similarity(w, candidate));
  return best;
}

}  // namespace stegnav::perception
