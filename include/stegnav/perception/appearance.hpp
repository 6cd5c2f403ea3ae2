#pragma once
// Appearance features (the default stand-in for CLIP image embeddings): an
// HSV colour histogram concatenated with a HOG-like gradient-orientation
// histogram, each L2-normalised, then the whole L2-normalised. Compared by
// cosine similarity. Definition in docs/perception.md.
#include <vector>

#include "stegnav/core/image.hpp"
#include "stegnav/perception/detection.hpp"

namespace stegnav::perception {

struct AppearanceConfig {
  int hue_bins = 8;         // HSV histogram bins over hue, >= 1
  int saturation_bins = 4;  // ... over saturation, >= 1
  int value_bins = 4;       // ... over value, >= 1
  int cells = 3;            // gradient histogram: cells x cells over the crop, >= 1
  int orientations = 8;     // unsigned orientation bins over [0, 180) degrees, >= 1
  int resize_px = 48;       // crop side after resizing for the gradients, >= 8
  double min_gradient = 8.0;  // gradient magnitudes below this (grey levels a pixel) are ignored

  int size() const {
    return hue_bins * saturation_bins * value_bins + cells * cells * orientations;
  }
};

// A unit-length feature vector (all zero when the crop has no pixels).
using AppearanceFeature = std::vector<float>;

// The feature of `box` of `rgb`; when `mask` is given (cropped to the box,
// see Mask) only its non-zero pixels count. The box is clipped to the image.
AppearanceFeature compute_appearance(const RgbImage& rgb, const Box2i& box, const Mask* mask,
                                     const AppearanceConfig& config = {});
// The feature of a whole image (e.g. a goal's reference image).
AppearanceFeature compute_appearance(const RgbImage& rgb, const AppearanceConfig& config = {});

// Cosine similarity in [-1, 1] (features are non-negative, so in [0, 1]);
// 0 when either is all zero. Throws stegnav::Error on a size mismatch.
float cosine_similarity(const AppearanceFeature& a, const AppearanceFeature& b);

}  // namespace stegnav::perception

namespace stegnav::perception {

// Locating an object in a whole reference image by appearance alone (what a
// vision-language model does when it compares a crop with a goal image):
// square windows of `scales` times the image's shorter side, laid over it
// with `overlap` between neighbours, plus the whole image.
struct WindowSearch {
  std::vector<double> scales{0.5, 0.35, 0.25};  // window sides as fractions of the shorter image side, in (0, 1]
  double overlap = 0.5;                         // of neighbouring windows, in [0, 1)
};

// The boxes of the search over a width x height image, the whole image first.
std::vector<Box2i> search_windows(int width_px, int height_px, const WindowSearch& search = {});

// One feature a window of search_windows().
std::vector<AppearanceFeature> window_features(const RgbImage& rgb, const WindowSearch& search = {},
                                               const AppearanceConfig& config = {});

// The best cosine similarity of `candidate` to any of `windows` (0 when empty).
float best_window_similarity(const std::vector<AppearanceFeature>& windows, const AppearanceFeature& candidate);

}  // namespace stegnav::perception
