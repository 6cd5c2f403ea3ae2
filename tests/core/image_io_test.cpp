#include <catch2/catch.hpp>

#include <cstdio>
#include <string>

#include "stegnav/core/image_io.hpp"
#include "support/temp_dir.hpp"

using namespace stegnav;

TEST_CASE("depth PNGs store millimetres and round trip", "[core]") {
  test::TempDir dir;
  DepthImage depth(4, 2, 0.0f);
  depth.at(1, 0) = 1.2344f;
  depth.at(2, 1) = 9.999f;
  const std::string path = dir.path("depth.png");
  write_depth_png_mm(path, depth);
  const DepthImage back = read_depth_png_mm(path);
  CHECK(back.at(0, 0) == 0.0f);
  CHECK(back.at(1, 0) == Approx(1.234f).margin(1e-6));
  CHECK(back.at(2, 1) == Approx(9.999f).margin(1e-6));
}

TEST_CASE("instance PNGs keep 16-bit ids and refuse larger ones", "[core]") {
  test::TempDir dir;
  InstanceImage ids(3, 1, 0);
  ids.at(0, 0) = 1;
  ids.at(1, 0) = 65535;
  const std::string path = dir.path("instance.png");
  write_instance_png16(path, ids);
  CHECK(read_instance_png16(path) == ids);
  ids.at(2, 0) = 70000;
  CHECK_THROWS_WITH(write_instance_png16(path, ids), Catch::Contains("70000"));
}

TEST_CASE("RGB PNGs round trip and a bad file is named", "[core]") {
  test::TempDir dir;
  RgbImage rgb(2, 2, 0);
  rgb.at(1, 1, 0) = 255;
  rgb.at(0, 1, 2) = 7;
  const std::string path = dir.path("rgb.png");
  write_rgb_png(path, rgb);
  CHECK(read_rgb_image(path) == rgb);
  const std::string garbage = dir.path("garbage.png");
  std::FILE* f = std::fopen(garbage.c_str(), "wb");
  std::fputs("not a png", f);
  std::fclose(f);
  CHECK_THROWS_WITH(read_rgb_image(garbage), Catch::Contains("garbage.png"));
}
