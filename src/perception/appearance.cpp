#include "stegnav/perception/appearance.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace stegnav::perception {
namespace {

void l2_normalise(float* begin, float* end) {
  double sum = 0.0;
  for (float* v = begin; v != end; ++v) sum += static_cast<double>(*v) * *v;
  if (sum <= 0.0) return;
  const float scale = static_cast<float>(1.0 / std::sqrt(sum));
  for (float* v = begin; v != end; ++v) *v *= scale;
}

// hue x saturation x value histogram of the masked pixels (8-bit HSV: hue in [0, 180))
void colour_histogram(const cv::Mat& rgb, const cv::Mat& mask, const AppearanceConfig& c, float* out) {
  cv::Mat hsv;
  cv::cvtColor(rgb, hsv, cv::COLOR_RGB2HSV);
  for (int y = 0; y < hsv.rows; ++y) {
    for (int x = 0; x < hsv.cols; ++x) {
      if (mask.at<std::uint8_t>(y, x) == 0) continue;
      const cv::Vec3b p = hsv.at<cv::Vec3b>(y, x);
      const int h = std::min(c.hue_bins - 1, p[0] * c.hue_bins / 180);
      const int s = std::min(c.saturation_bins - 1, p[1] * c.saturation_bins / 256);
      const int v = std::min(c.value_bins - 1, p[2] * c.value_bins / 256);
      out[(h * c.saturation_bins + s) * c.value_bins + v] += 1.0f;
    }
  }
}

// cells x cells grid of unsigned gradient-orientation histograms weighted by
// magnitude, on the crop resized to resize_px (so it does not depend on scale)
void gradient_histogram(const cv::Mat& rgb, const cv::Mat& mask, const AppearanceConfig& c, float* out) {
  cv::Mat grey, small, small_mask, gx, gy;
  cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
  cv::resize(grey, small, {c.resize_px, c.resize_px}, 0, 0, cv::INTER_AREA);
  cv::resize(mask, small_mask, {c.resize_px, c.resize_px}, 0, 0, cv::INTER_NEAREST);
  cv::Sobel(small, gx, CV_32F, 1, 0, 3, 1.0 / 8.0);
  cv::Sobel(small, gy, CV_32F, 0, 1, 3, 1.0 / 8.0);
  for (int y = 0; y < c.resize_px; ++y) {
    for (int x = 0; x < c.resize_px; ++x) {
      if (small_mask.at<std::uint8_t>(y, x) == 0) continue;
      const float dx = gx.at<float>(y, x), dy = gy.at<float>(y, x);
      const float magnitude = std::sqrt(dx * dx + dy * dy);
      if (magnitude < c.min_gradient) continue;
      double angle_deg = std::atan2(dy, dx) * (180.0 / 3.14159265358979323846);
      if (angle_deg < 0) angle_deg += 180.0;
      if (angle_deg >= 180.0) angle_deg -= 180.0;  // unsigned: theta and theta + 180 agree
      const int bin = std::min(c.orientations - 1, static_cast<int>(angle_deg / 180.0 * c.orientations));
      const int cell = (y * c.cells / c.resize_px) * c.cells + x * c.cells / c.resize_px;
      out[cell * c.orientations + bin] += magnitude;
    }
  }
}

void check_config(const AppearanceConfig& c) {
  if (c.hue_bins < 1 || c.saturation_bins < 1 || c.value_bins < 1 || c.cells < 1 ||
      c.orientations < 1 || c.resize_px < 8) {
    throw Error("appearance config: bins, cells and orientations must be >= 1, resize_px >= 8");
  }
}

}  // namespace

AppearanceFeature compute_appearance(const RgbImage& rgb, const Box2i& box, const Mask* mask,
                                     const AppearanceConfig& config) {
  check_config(config);
  if (mask != nullptr && (mask->width() != box.width_px() || mask->height() != box.height_px())) {
    throw Error(cat("appearance: mask is ", mask->width(), "x", mask->height(), ", box is ",
                    box.width_px(), "x", box.height_px(), ": must match"));
  }
  AppearanceFeature feature(config.size(), 0.0f);
  // the box clipped to the image, and its offset into the mask
  const int x0 = std::max(0, box.x0), y0 = std::max(0, box.y0);
  const int x1 = std::min(rgb.width(), box.x1), y1 = std::min(rgb.height(), box.y1);
  if (x1 <= x0 || y1 <= y0) return feature;
  cv::Mat whole(rgb.height(), rgb.width(), CV_8UC3, const_cast<std::uint8_t*>(rgb.data()));
  const cv::Mat crop = whole(cv::Rect(x0, y0, x1 - x0, y1 - y0));
  cv::Mat crop_mask(y1 - y0, x1 - x0, CV_8UC1, cv::Scalar(255));
  if (mask != nullptr) {
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x) crop_mask.at<std::uint8_t>(y - y0, x - x0) = mask->at(x - box.x0, y - box.y0);
    }
  }
  // each part normalised on its own, then the whole
  const int colour_size = config.hue_bins * config.saturation_bins * config.value_bins;
  colour_histogram(crop, crop_mask, config, feature.data());
  gradient_histogram(crop, crop_mask, config, feature.data() + colour_size);
  l2_normalise(feature.data(), feature.data() + colour_size);
  l2_normalise(feature.data() + colour_size, feature.data() + feature.size());
  l2_normalise(feature.data(), feature.data() + feature.size());
  return feature;
}

AppearanceFeature compute_appearance(const RgbImage& rgb, const AppearanceConfig& config) {
  return compute_appearance(rgb, Box2i{0, 0, rgb.width(), rgb.height()}, nullptr, config);
}

float cosine_similarity(const AppearanceFeature& a, const AppearanceFeature& b) {
  if (a.size() != b.size()) {
    throw Error(cat("appearance: features of sizes ", a.size(), " and ", b.size(), " cannot be compared"));
  }
  double dot = 0.0, na = 0.0, nb = 0.0;
  for (size_t i = 0; i < a.size(); ++i) {
    dot += static_cast<double>(a[i]) * b[i];
    na += static_cast<double>(a[i]) * a[i];
    nb += static_cast<double>(b[i]) * b[i];
  }
  if (na <= 0.0 || nb <= 0.0) return 0.0f;
  return static_cast<float>(dot / std::sqrt(na * nb));
}

}  // namespace stegnav::perception
