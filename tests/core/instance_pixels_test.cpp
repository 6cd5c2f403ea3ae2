#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <random>
#include <vector>

#include "stegnav/core/instance_pixels.hpp"

using namespace stegnav;

namespace {

// the same figures, the slow way: a map over the pixels
struct Expected {
  int area = 0;
  Box2i box{1 << 30, 1 << 30, 0, 0};
  std::vector<float> depths;
};

std::map<std::uint32_t, Expected> by_map(const InstanceImage& instance, const DepthImage& depth) {
  std::map<std::uint32_t, Expected> out;
  for (int y = 0; y < instance.height(); ++y) {
    for (int x = 0; x < instance.width(); ++x) {
      const std::uint32_t id = instance.at(x, y);
      if (id == 0) continue;
      Expected& e = out[id];
      ++e.area;
      e.box = {std::min(e.box.x0, x), std::min(e.box.y0, y), std::max(e.box.x1, x + 1), std::max(e.box.y1, y + 1)};
      if (depth.at(x, y) > 0.0f) e.depths.push_back(depth.at(x, y));
    }
  }
  return out;
}

}  // namespace

TEST_CASE("instance pixels: areas, boxes, depths and medians equal a per-pixel map's", "[core]") {
  std::mt19937_64 rng(5);
  InstancePixelGroups groups;
  for (int trial = 0; trial < 20; ++trial) {
    const int w = 1 + static_cast<int>(rng() % 40), h = 1 + static_cast<int>(rng() % 30);
    InstanceImage instance(w, h);
    DepthImage depth(w, h);
    const std::uint32_t ids = 1 + static_cast<std::uint32_t>(rng() % 9);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        // ids up to 1000 apart, some pixels background, some depths invalid
        instance.at(x, y) = rng() % 4 == 0 ? 0 : static_cast<std::uint32_t>(1 + (rng() % ids) * 111);
        depth.at(x, y) = rng() % 5 == 0 ? 0.0f : static_cast<float>(rng() % 1000) / 100.0f;
      }
    }
    groups.group(instance, depth);
    const std::map<std::uint32_t, Expected> expected = by_map(instance, depth);
    REQUIRE(groups.instances().size() == expected.size());
    auto e = expected.begin();
    for (const InstancePixels& pixels : groups.instances()) {
      INFO("trial " << trial << " id " << pixels.id);
      REQUIRE(pixels.id == e->first);
      CHECK(pixels.area_px == e->second.area);
      CHECK(pixels.box.x0 == e->second.box.x0);
      CHECK(pixels.box.y0 == e->second.box.y0);
      CHECK(pixels.box.x1 == e->second.box.x1);
      CHECK(pixels.box.y1 == e->second.box.y1);
      CHECK(pixels.depth_end - pixels.depth_begin == e->second.depths.size());
      std::vector<float> sorted = e->second.depths;
      std::sort(sorted.begin(), sorted.end());
      const double median = groups.median_depth_m(pixels);
      if (sorted.empty()) {
        CHECK(std::isinf(median));
      } else {
        CHECK(median == Approx(sorted[sorted.size() / 2]));
      }
      ++e;
    }
  }
}

TEST_CASE("instance pixels: an empty frame has no instance; mismatched sizes are an error", "[core]") {
  InstancePixelGroups groups;
  groups.group(InstanceImage(4, 3), DepthImage(4, 3));
  CHECK(groups.instances().empty());
  CHECK_THROWS_WITH(groups.group(InstanceImage(4, 3), DepthImage(3, 4)), Catch::Contains("must match"));
}
