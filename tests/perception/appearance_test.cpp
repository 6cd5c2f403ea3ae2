#include "stegnav/perception/appearance.hpp"

#include <catch2/catch.hpp>
#include <cmath>

namespace stegnav::perception {
namespace {

RgbImage uniform_image(int size_px, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  RgbImage image(size_px, size_px);
  for (int y = 0; y < size_px; ++y) {
    for (int x = 0; x < size_px; ++x) {
      image.at(x, y, 0) = r;
      image.at(x, y, 1) = g;
      image.at(x, y, 2) = b;
    }
  }
  return image;
}

// A textured object on grey: a red body of side side_px at (x0, y0) with a
// yellow horizontal band and a dark vertical bar, all in proportion to its size.
RgbImage object_scene(int size_px, int x0, int y0, int side_px) {
  RgbImage image = uniform_image(size_px, 128, 128, 128);
  for (int y = y0; y < y0 + side_px; ++y) {
    for (int x = x0; x < x0 + side_px; ++x) {
      const double u = double(x - x0) / side_px, v = double(y - y0) / side_px;
      std::uint8_t r = 200, g = 30, b = 30;
      if (v > 0.4 && v < 0.6) g = 200;            // yellow band
      if (u > 0.7 && u < 0.8) r = g = b = 20;      // dark bar
      image.at(x, y, 0) = r;
      image.at(x, y, 1) = g;
      image.at(x, y, 2) = b;
    }
  }
  return image;
}

}  // namespace

TEST_CASE("appearance of identical crops has similarity 1", "[perception]") {
  const RgbImage image = object_scene(96, 20, 20, 40);
  const Box2i box{20, 20, 60, 60};
  const AppearanceFeature a = compute_appearance(image, box, nullptr);
  const AppearanceFeature b = compute_appearance(image, box, nullptr);
  REQUIRE(a.size() == size_t(AppearanceConfig{}.size()));
  CHECK(a.size() == 8 * 4 * 4 + 3 * 3 * 8);
  CHECK(cosine_similarity(a, b) == Approx(1.0f).margin(1e-5));
  double norm = 0.0;
  for (float v : a) norm += double(v) * v;
  CHECK(std::sqrt(norm) == Approx(1.0).margin(1e-5));
}

TEST_CASE("appearance separates a red crop from a blue one", "[perception]") {
  const AppearanceFeature red = compute_appearance(uniform_image(32, 220, 20, 20));
  const AppearanceFeature blue = compute_appearance(uniform_image(32, 20, 20, 220));
  CHECK(cosine_similarity(red, blue) < 0.2f);
  // and the textured red object from a blue copy of it
  RgbImage object = object_scene(64, 0, 0, 64), recoloured = object;
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) std::swap(recoloured.at(x, y, 0), recoloured.at(x, y, 2));
  }
  CHECK(cosine_similarity(compute_appearance(object), compute_appearance(recoloured)) < 0.75f);
}

TEST_CASE("appearance is stable under a small shift and scale", "[perception]") {
  const RgbImage image = object_scene(128, 30, 30, 48);
  const AppearanceFeature reference = compute_appearance(image, Box2i{30, 30, 78, 78}, nullptr);
  // the same object, a little larger and elsewhere, cropped with a 2-pixel offset
  const RgbImage moved = object_scene(128, 40, 36, 56);
  const AppearanceFeature shifted = compute_appearance(moved, Box2i{42, 37, 98, 92}, nullptr);
  CHECK(cosine_similarity(reference, shifted) > 0.85f);
  // a different object (blue, no band) is less similar than the moved one
  const AppearanceFeature other = compute_appearance(uniform_image(48, 20, 20, 220));
  CHECK(cosine_similarity(reference, other) < cosine_similarity(reference, shifted) - 0.3f);
}

TEST_CASE("a mask restricts the appearance to the object", "[perception]") {
  // the same red square inside a green and inside a magenta surround (of
  // about the same brightness, so the square's edges look alike): masked to
  // the square the two crops look alike, unmasked they do not
  const auto square_on = [](std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    RgbImage image = uniform_image(40, r, g, b);
    for (int y = 10; y < 30; ++y) {
      for (int x = 10; x < 30; ++x) {
        image.at(x, y, 0) = 220;
        image.at(x, y, 1) = 20;
        image.at(x, y, 2) = 20;
      }
    }
    return image;
  };
  Mask mask(40, 40);
  for (int y = 10; y < 30; ++y) {
    for (int x = 10; x < 30; ++x) mask.at(x, y) = 255;
  }
  const RgbImage on_green = square_on(20, 200, 20), on_magenta = square_on(255, 20, 255);
  const Box2i box{0, 0, 40, 40};
  const float masked = cosine_similarity(compute_appearance(on_green, box, &mask),
                                         compute_appearance(on_magenta, box, &mask));
  const float unmasked = cosine_similarity(compute_appearance(on_green, box, nullptr),
                                           compute_appearance(on_magenta, box, nullptr));
  CHECK(masked > 0.9f);
  CHECK(unmasked < masked - 0.2f);

  const RgbImage& image = on_green;
  Mask wrong(10, 10);
  CHECK_THROWS_WITH(compute_appearance(image, Box2i{0, 0, 40, 40}, &wrong),
                    "appearance: mask is 10x10, box is 40x40: must match");
}

}  // namespace stegnav::perception
