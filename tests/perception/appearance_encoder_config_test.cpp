#include "stegnav/perception/appearance_encoder_config.hpp"

#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "perception/tiny_onnx.hpp"
#include "support/temp_dir.hpp"

namespace stegnav::perception {
namespace {

AppearanceEncoderConfig parse_encoder_config(const std::string& text) {
  const nlohmann::json json = nlohmann::json::parse(text);
  return read_appearance_encoder_config(JsonFields(json, "run.json", "appearance"));
}

}  // namespace

TEST_CASE("appearance encoder config chooses pixels by default", "[perception]") {
  const AppearanceEncoderConfig defaults = parse_encoder_config("{}");
  CHECK(defaults.encoder == AppearanceEncoderKind::pixels);
  const std::unique_ptr<AppearanceEncoder> encoder = make_appearance_encoder(defaults);
  CHECK(encoder->name() == "pixels");
  CHECK(encoder->feature_size() == AppearanceConfig{}.size());
  // the same feature as compute_appearance, crop and whole image
  RgbImage image(40, 30, 0);
  for (int y = 5; y < 20; ++y) {
    for (int x = 8; x < 30; ++x) image.at(x, y, 0) = 200;
  }
  const Box2i box{6, 4, 32, 22};
  CHECK(encoder->encode(image, box, nullptr) == compute_appearance(image, box, nullptr));
  CHECK(encoder->encode_image(image) == compute_appearance(image));

  const AppearanceEncoderConfig custom = parse_encoder_config(R"({"encoder": "pixels", "pixels": {"hue_bins": 6, "cells": 2}})");
  CHECK(custom.pixels.hue_bins == 6);
  CHECK(custom.pixels.cells == 2);
  CHECK(custom.pixels.orientations == AppearanceConfig{}.orientations);
  CHECK(make_appearance_encoder(custom)->feature_size() == 6 * 4 * 4 + 2 * 2 * 8);
}

TEST_CASE("appearance encoder config errors name the field", "[perception]") {
  CHECK_THROWS_WITH(parse_encoder_config(R"({"encoder": "sift"})"),
                    "run.json: appearance.encoder = \"sift\": must be \"pixels\" or \"clip\"");
  CHECK_THROWS_WITH(parse_encoder_config(R"({"encoders": "clip"})"), "run.json: appearance.encoders: unknown field");
  CHECK_THROWS_WITH(parse_encoder_config(R"({"pixels": {"hue_bins": 0}})"), "run.json: appearance.pixels.hue_bins = 0: must be >= 1");
  CHECK_THROWS_WITH(parse_encoder_config(R"({"pixels": {"bins": 3}})"), "run.json: appearance.pixels.bins: unknown field");
  CHECK_THROWS_WITH(parse_encoder_config(R"({"encoder": "clip"})"), "run.json: appearance.clip: model_path: required");
  // a clip section is checked while the encoder is still "pixels"
  CHECK_THROWS_WITH(parse_encoder_config(R"({"clip": {"model_path": "c.onnx", "input_px": 224}})"),
                    "run.json: appearance.clip.input_px: unknown field");
}

TEST_CASE("appearance encoder config makes a clip encoder from its model", "[perception]") {
  test::TempDir dir;
  CHECK_THROWS_WITH(make_appearance_encoder(parse_encoder_config(cat(R"({"encoder": "clip", "clip": {"model_path": ")",
                                                      dir.path("none.onnx"), "\"}}"))),
                    dir.path("none.onnx") + ": clip encoder: no such file");
  const test::TinyModel model = test::make_tiny_onnx("encoder", dir.path("encoder.onnx"));
  if (model.path.empty()) {
    WARN("skipped: " << model.skip_reason);
    return;
  }
  const std::unique_ptr<AppearanceEncoder> encoder =
      make_appearance_encoder(parse_encoder_config(cat(R"({"encoder": "clip", "clip": {"model_path": ")", model.path, "\"}}")));
  CHECK(encoder->name() == "clip");
  CHECK(encoder->feature_size() == 4);
}

}  // namespace stegnav::perception
