#pragma once
// Which appearance encoder a run uses, read from a config section such as
//   "appearance": {"encoder": "clip", "clip": {"model_path": "clip-vit-b32.onnx"}}
// "pixels" (the default) is compute_appearance with the "pixels" fields;
// "clip" is ClipEncoder with the "clip" fields (a "clip" section, when
// given, is checked even while the encoder is "pixels").
#include <memory>
#include <string>

#include "stegnav/core/json_fields.hpp"
#include "stegnav/perception/appearance_encoder.hpp"
#include "stegnav/perception/clip_encoder.hpp"

namespace stegnav::perception {

enum class AppearanceEncoderKind { pixels, clip };

struct AppearanceEncoderConfig {
  AppearanceEncoderKind encoder = AppearanceEncoderKind::pixels;  // JSON "encoder": "pixels" | "clip"
  AppearanceConfig pixels;  // JSON "pixels": {...}, the fields of AppearanceConfig
  ClipEncoderConfig clip;   // JSON "clip": {...}; required (its model_path) when encoder = "clip"
};

// Reads the fields of `fields` over the defaults; unknown keys and values out
// of range are errors naming the field.
AppearanceEncoderConfig read_appearance_encoder_config(JsonFields fields);

// The chosen encoder; ClipEncoder's errors (a missing model file, ...) pass through.
std::unique_ptr<AppearanceEncoder> make_appearance_encoder(const AppearanceEncoderConfig& config);

}  // namespace stegnav::perception
