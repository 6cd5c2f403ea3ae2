#include <catch2/catch.hpp>

#include <algorithm>

#include "stegnav/perception/appearance.hpp"

using namespace stegnav;
using namespace stegnav::perception;

namespace {

// a grey image with a red-and-white striped square at (x0, y0)
RgbImage scene_with_patch(int width, int height, int x0, int y0, int side) {
  RgbImage image(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      std::uint8_t* p = image.pixel(x, y);
      const bool in = x >= x0 && x < x0 + side && y >= y0 && y < y0 + side;
      const bool stripe = ((x - x0) / 4) % 2 == 0;
      p[0] = in ? 220 : static_cast<std::uint8_t>(90 + (x * 7 + y * 3) % 40);
      p[1] = in ? (stripe ? 220 : 30) : static_cast<std::uint8_t>(100 + (x * 5 + y * 11) % 30);
      p[2] = in ? (stripe ? 220 : 30) : static_cast<std::uint8_t>(95 + (x * 13 + y) % 35);
    }
  }
  return image;
}

}  // namespace

TEST_CASE("search windows start with the whole image and cover it at every scale", "[perception]") {
  WindowSearch search;
  search.scales = {0.5, 0.25};
  const std::vector<Box2i> boxes = search_windows(200, 100, search);
  REQUIRE(!boxes.empty());
  CHECK(boxes.front().x0 == 0);
  CHECK(boxes.front().x1 == 200);
  CHECK(boxes.front().y1 == 100);
  for (double scale : search.scales) {
    const int side = static_cast<int>(scale * 100);
    std::vector<std::uint8_t> covered(200 * 100, 0);
    int count = 0;
    for (size_t b = 1; b < boxes.size(); ++b) {
      if (boxes[b].width_px() != side) continue;
      ++count;
      CHECK(boxes[b].height_px() == side);
      CHECK(boxes[b].x0 >= 0);
      CHECK(boxes[b].x1 <= 200);
      CHECK(boxes[b].y1 <= 100);
      for (int y = boxes[b].y0; y < boxes[b].y1; ++y) {
        for (int x = boxes[b].x0; x < boxes[b].x1; ++x) covered[static_cast<size_t>(y * 200 + x)] = 1;
      }
    }
    CHECK(count > 1);
    CHECK(std::count(covered.begin(), covered.end(), 0) == 0);
  }
  CHECK(search_windows(0, 10).empty());
  search.overlap = 1.0;
  CHECK_THROWS(search_windows(10, 10, search));
}

TEST_CASE("a crop is found in a larger image by its best window", "[perception]") {
  const RgbImage scene = scene_with_patch(256, 256, 150, 40, 60);
  const RgbImage crop_scene = scene_with_patch(60, 60, 0, 0, 60);
  const AppearanceFeature crop = compute_appearance(crop_scene);
  const AppearanceFeature whole = compute_appearance(scene);
  const std::vector<AppearanceFeature> windows = window_features(scene);
  const float located = best_window_similarity(windows, crop);
  // the whole image is mostly background; a window holds mostly the patch
  CHECK(located > cosine_similarity(whole, crop) + 0.2f);
  CHECK(located >= cosine_similarity(whole, crop));
  // an image without the patch does not hold it anywhere
  const RgbImage empty_scene = scene_with_patch(256, 256, 0, 0, 0);
  CHECK(best_window_similarity(window_features(empty_scene), crop) < located - 0.2f);
  CHECK(best_window_similarity({}, crop) == 0.0f);
}
