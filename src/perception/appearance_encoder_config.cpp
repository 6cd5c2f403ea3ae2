#include "stegnav/perception/appearance_encoder_config.hpp"

namespace stegnav::perception {
namespace {

AppearanceConfig read_pixels(JsonFields fields) {
  AppearanceConfig c;
  const auto at_least = [](int least) { return [least](int v) { return v >= least; }; };
  fields.read("hue_bins", &c.hue_bins, at_least(1), ">= 1");
  fields.read("saturation_bins", &c.saturation_bins, at_least(1), ">= 1");
  fields.read("value_bins", &c.value_bins, at_least(1), ">= 1");
  fields.read("cells", &c.cells, at_least(1), ">= 1");
  fields.read("orientations", &c.orientations, at_least(1), ">= 1");
  fields.read("resize_px", &c.resize_px, at_least(8), ">= 8");
  fields.read("min_gradient", &c.min_gradient, [](double v) { return v >= 0; }, ">= 0");
  fields.finish();
  return c;
}

}  // namespace

AppearanceEncoderConfig read_appearance_encoder_config(JsonFields fields) {
  AppearanceEncoderConfig c;
  std::string encoder = "pixels";
  fields.read("encoder", &encoder);
  if (encoder == "pixels") {
    c.encoder = AppearanceEncoderKind::pixels;
  } else if (encoder == "clip") {
    c.encoder = AppearanceEncoderKind::clip;
  } else {
    throw Error(cat(fields.where("encoder"), " = \"", encoder, "\": must be \"pixels\" or \"clip\""));
  }
  c.pixels = read_pixels(fields.object("pixels"));
  // a "clip" section is read (and checked) whenever it is given, so a typo
  // does not wait for the switch to "clip"
  if (c.encoder == AppearanceEncoderKind::clip || fields.has("clip")) {
    c.clip = read_clip_encoder_config(fields.object("clip"));
  } else {
    fields.object("clip");  // marks the (absent) key seen
  }
  fields.finish();
  return c;
}

std::unique_ptr<AppearanceEncoder> make_appearance_encoder(const AppearanceEncoderConfig& config) {
  if (config.encoder == AppearanceEncoderKind::clip) return std::make_unique<ClipEncoder>(config.clip);
  return std::make_unique<PixelAppearanceEncoder>(config.pixels);
}

}  // namespace stegnav::perception
