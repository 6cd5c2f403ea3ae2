#include "stegnav/perception/clip_encoder.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>

#include "perception/tiny_onnx.hpp"
#include "support/temp_dir.hpp"

namespace stegnav::perception {
namespace {

// The tiny encoder (make_tiny_onnx.py, ENCODER_WEIGHTS): the channel means
// m of its normalised input mixed by a fixed 3 x 4 matrix W, out = m W.
constexpr double kWeights[3][4] = {{1.0, 0.0, 0.5, 0.0}, {0.0, 1.0, 0.5, 0.0}, {0.0, 0.0, 1.0, 2.0}};

RgbImage uniform_image(int width_px, int height_px, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  RgbImage image(width_px, height_px);
  for (int y = 0; y < height_px; ++y) {
    for (int x = 0; x < width_px; ++x) {
      image.at(x, y, 0) = r;
      image.at(x, y, 1) = g;
      image.at(x, y, 2) = b;
    }
  }
  return image;
}

// By hand: a uniform colour normalised with CLIP's mean and std, times W,
// L2-normalised.
std::vector<double> expected_feature(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  const ClipEncoderConfig defaults;
  const double rgb[3] = {double(r), double(g), double(b)};
  std::vector<double> out(4, 0.0);
  for (int k = 0; k < 3; ++k) {
    const double normalised = (rgb[k] / 255.0 - defaults.mean_rgb[k]) / defaults.std_rgb[k];
    for (int j = 0; j < 4; ++j) out[j] += normalised * kWeights[k][j];
  }
  double norm = 0.0;
  for (double v : out) norm += v * v;
  for (double& v : out) v /= std::sqrt(norm);
  return out;
}

void check_feature(const AppearanceFeature& feature, const std::vector<double>& expected) {
  REQUIRE(feature.size() == expected.size());
  for (size_t j = 0; j < expected.size(); ++j) CHECK(feature[j] == Approx(expected[j]).margin(2e-3));
}

#define STEGNAV_TINY_ENCODER(var, file)                              \
  const test::TinyModel var = test::make_tiny_onnx("encoder", file); \
  if (var.path.empty()) {                                            \
    WARN("skipped: " << var.skip_reason);                            \
    return;                                                          \
  }

ClipEncoderConfig tiny_clip_config(const std::string& model) {
  ClipEncoderConfig config;
  config.model_path = model;
  return config;
}

}  // namespace

TEST_CASE("clip encoder output matches the tiny model computed by hand", "[perception]") {
  test::TempDir dir;
  STEGNAV_TINY_ENCODER(model, dir.path("encoder.onnx"));
  ClipEncoder encoder(tiny_clip_config(model.path));
  CHECK(encoder.feature_size() == 4);
  CHECK(encoder.name() == "clip");
  const AppearanceFeature red = encoder.encode_image(uniform_image(50, 30, 220, 20, 20));
  check_feature(red, expected_feature(220, 20, 20));
  const AppearanceFeature teal = encoder.encode_image(uniform_image(300, 300, 20, 160, 170));
  check_feature(teal, expected_feature(20, 160, 170));
  double norm = 0.0;
  for (float v : teal) norm += double(v) * v;
  CHECK(std::sqrt(norm) == Approx(1.0).margin(1e-5));
  CHECK(cosine_similarity(red, red) == Approx(1.0f).margin(1e-5));
}

TEST_CASE("clip encoder crops the box and blanks the pixels outside the mask", "[perception]") {
  test::TempDir dir;
  STEGNAV_TINY_ENCODER(model, dir.path("encoder.onnx"));
  ClipEncoder encoder(tiny_clip_config(model.path));
  const std::vector<double> red = expected_feature(220, 20, 20);
  // a red square at (10, 10), side 20, in a green and in a blue surround
  RgbImage green = uniform_image(64, 48, 30, 200, 40), blue = uniform_image(64, 48, 30, 40, 200);
  for (int y = 10; y < 30; ++y) {
    for (int x = 10; x < 30; ++x) {
      for (RgbImage* image : {&green, &blue}) {
        image->at(x, y, 0) = 220;
        image->at(x, y, 1) = 20;
        image->at(x, y, 2) = 20;
      }
    }
  }
  // the box alone: the surround does not count
  check_feature(encoder.encode(green, Box2i{10, 10, 30, 30}, nullptr), red);
  // a wider box with a mask of the square: the masked-out pixels become the
  // mean colour (0 after normalising), which the linear tiny model maps to 0,
  // so only the square's direction is left, whatever the surround
  const Box2i wide{4, 6, 40, 34};
  Mask mask(wide.width_px(), wide.height_px(), 0);
  for (int y = 10; y < 30; ++y) {
    for (int x = 10; x < 30; ++x) mask.at(x - wide.x0, y - wide.y0) = 255;
  }
  check_feature(encoder.encode(green, wide, &mask), red);
  check_feature(encoder.encode(blue, wide, &mask), red);
  // without the mask the surround shows
  const AppearanceFeature unmasked = encoder.encode(green, wide, nullptr);
  CHECK(std::abs(unmasked[1] - red[1]) > 0.1);
  // nothing to encode: all zero, of the feature's size
  CHECK(encoder.encode(green, Box2i{70, 0, 90, 10}, nullptr) == AppearanceFeature(4, 0.0f));
  CHECK(encoder.encode(green, wide, &mask) != AppearanceFeature(4, 0.0f));
  CHECK_THROWS_WITH(encoder.encode(green, Box2i{0, 0, 8, 8}, &mask),
                    "clip encoder: mask is 36x28, box is 8x8: must match");
}

TEST_CASE("clip encoder names a missing or unreadable model file", "[perception]") {
  test::TempDir dir;
  const std::string missing = dir.path("missing.onnx");
  CHECK_THROWS_WITH(ClipEncoder(tiny_clip_config(missing)), missing + ": clip encoder: no such file");
  const std::string garbage = dir.path("garbage.onnx");
  std::ofstream(garbage) << "not a model";
  CHECK_THROWS_WITH(ClipEncoder(tiny_clip_config(garbage)),
                    Catch::StartsWith(garbage + ": clip encoder: not a readable ONNX model"));
  CHECK_THROWS_WITH(ClipEncoder(ClipEncoderConfig{}), "clip encoder: model_path: required");
}

TEST_CASE("clip encoder config is read strictly", "[perception]") {
  const auto parse = [](const char* text) {
    const nlohmann::json json = nlohmann::json::parse(text);
    return read_clip_encoder_config(JsonFields(json, "clip.json"));
  };
  const ClipEncoderConfig config = parse(R"({"model_path": "clip.onnx", "input_size_px": 336,
      "mean_rgb": [0.5, 0.5, 0.5]})");
  CHECK(config.model_path == "clip.onnx");
  CHECK(config.input_size_px == 336);
  CHECK(config.mean_rgb == std::array<double, 3>{0.5, 0.5, 0.5});
  CHECK(config.std_rgb == ClipEncoderConfig{}.std_rgb);
  CHECK(ClipEncoderConfig{}.mean_rgb[0] == 0.48145466);
  CHECK_THROWS_WITH(parse(R"({"model_path": "c.onnx", "normalize": true})"), "clip.json: normalize: unknown field");
  CHECK_THROWS_WITH(parse(R"({"input_size_px": 224})"), "clip.json: model_path: required");
  CHECK_THROWS_WITH(parse(R"({"model_path": "c.onnx", "mean_rgb": [0.5, 0.5]})"),
                    "clip.json: mean_rgb = [0.5,0.5]: must be 3 numbers (r, g, b)");
  CHECK_THROWS_WITH(parse(R"({"model_path": "c.onnx", "std_rgb": [0.5, 0, 0.5]})"),
                    "clip.json: std_rgb: every value must be > 0");
  CHECK_THROWS_WITH(parse(R"({"model_path": "c.onnx", "input_size_px": 8})"),
                    "clip.json: input_size_px = 8: must be in [16, 1024]");
}

}  // namespace stegnav::perception
