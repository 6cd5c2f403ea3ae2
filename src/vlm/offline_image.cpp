#include "offline_image.hpp"

#include <algorithm>
#include <cmath>

#include "stegnav/perception/appearance.hpp"

namespace stegnav::vlm::offline {
namespace {

// Counts colour names over the box [x0, x1) x [y0, y1), sampling about 64 x 64 pixels.
std::map<std::string, double> count_names(const RgbImage& image, const ReasonerPriors& priors, int x0, int y0,
                                          int x1, int y1, bool ring_only, int ring_px) {
  std::map<std::string, double> counts;
  const int step_x = std::max(1, (x1 - x0) / 64);
  const int step_y = std::max(1, (y1 - y0) / 64);
  for (int y = y0; y < y1; y += step_y) {
    for (int x = x0; x < x1; x += step_x) {
      if (ring_only && x >= ring_px && x < image.width() - ring_px && y >= ring_px &&
          y < image.height() - ring_px) {
        continue;
      }
      double h = 0, s = 0, v = 0;
      rgb_to_hsv(image.pixel(x, y), &h, &s, &v);
      const std::string name = priors.colour_name(h, s, v);
      if (!name.empty()) counts[name] += 1.0;
    }
  }
  return counts;
}

std::vector<std::pair<double, std::string>> ranked(const std::map<std::string, double>& counts) {
  std::vector<std::pair<double, std::string>> order;
  for (const auto& [name, count] : counts) order.emplace_back(count, name);
  std::sort(order.begin(), order.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first > b.first : a.second < b.second;
  });
  return order;
}

}  // namespace

void rgb_to_hsv(const std::uint8_t* rgb, double* hue_deg, double* saturation, double* value) {
  const double r = rgb[0] / 255.0, g = rgb[1] / 255.0, b = rgb[2] / 255.0;
  const double max = std::max({r, g, b});
  const double min = std::min({r, g, b});
  const double range = max - min;
  *value = max;
  *saturation = max > 0.0 ? range / max : 0.0;
  double hue = 0.0;
  if (range > 0.0) {
    if (max == r) hue = 60.0 * std::fmod((g - b) / range, 6.0);
    else if (max == g) hue = 60.0 * ((b - r) / range + 2.0);
    else hue = 60.0 * ((r - g) / range + 4.0);
  }
  if (hue < 0.0) hue += 360.0;
  *hue_deg = hue >= 360.0 ? hue - 360.0 : hue;
}

Feature appearance(const RgbImage& image) { return perception::compute_appearance(image); }

double similarity(const Feature& a, const Feature& b) {
  if (a.empty() || b.empty() || a.size() != b.size()) return 0.0;
  return std::clamp(static_cast<double>(perception::cosine_similarity(a, b)), 0.0, 1.0);
}

ReferenceWindows reference_windows(const RgbImage& reference) {
  return ReferenceWindows{perception::window_features(reference)};
}

double located_similarity(const ReferenceWindows& reference, const RgbImage& view) {
  const Feature candidate = appearance(view);
  return std::clamp(static_cast<double>(perception::best_window_similarity(reference.windows, candidate)), 0.0, 1.0);
}

double ColourReading::share_of(const std::string& name) const {
  const auto it = share.find(name);
  return it == share.end() ? 0.0 : it->second;
}

ColourReading read_colour(const RgbImage& image, const ReasonerPriors& priors, double centre_fraction) {
  ColourReading reading;
  if (image.empty()) return reading;
  const int w = image.width(), h = image.height();
  const int box_w = std::max(1, static_cast<int>(std::lround(w * centre_fraction)));
  const int box_h = std::max(1, static_cast<int>(std::lround(h * centre_fraction)));
  const int x0 = (w - box_w) / 2, y0 = (h - box_h) / 2;
  std::map<std::string, double> counts = count_names(image, priors, x0, y0, x0 + box_w, y0 + box_h, false, 0);
  const int ring_px = std::max(1, std::min(w, h) / 10);
  const auto border = ranked(count_names(image, priors, 0, 0, w, h, true, ring_px));
  double total = 0.0;
  for (const auto& entry : counts) total += entry.second;
  const auto order = ranked(counts);
  if (order.size() >= 2 && !border.empty() && order[0].second == border[0].second &&
      order[1].first >= 0.2 * total) {
    total -= order[0].first;
    counts.erase(order[0].second);
  }
  if (total <= 0.0) return reading;
  for (const auto& [name, count] : counts) reading.share[name] = count / total;
  reading.dominant = ranked(counts).front().second;
  return reading;
}

}  // namespace stegnav::vlm::offline
