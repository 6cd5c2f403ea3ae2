#pragma once
// An optional appearance encoder: a CLIP image tower (or any image encoder)
// exported to ONNX, input [1, 3, S, S] float, one output of D values, run on
// the CPU through OpenCV DNN. Preprocessing (docs/perception.md, "CLIP
// encoder"): the crop in [0, 1], normalised per channel with mean and std,
// pixels outside the mask set to 0 (the mean colour), padded to a square
// with 0 and resized to S. The output is L2-normalised; unlike the pixel
// feature it can have negative values, so cosine similarity is in [-1, 1].
#include <array>
#include <memory>
#include <string>

#include "stegnav/core/json_fields.hpp"
#include "stegnav/perception/appearance_encoder.hpp"

namespace stegnav::perception {

struct ClipEncoderConfig {
  std::string model_path;      // the .onnx file; required
  int input_size_px = 224;     // the model's input side S (in pixels), [16, 1024]
  std::array<double, 3> mean_rgb = {0.48145466, 0.4578275, 0.40821073};  // CLIP's, per channel of [0, 1] RGB
  std::array<double, 3> std_rgb = {0.26862954, 0.26130258, 0.27577711};  // CLIP's, each > 0

  // Throws stegnav::Error naming `where` and the field.
  void validate(const std::string& where) const;
};

// Reads the fields of `fields` over the defaults; unknown keys are errors
// (mean_rgb and std_rgb are lists of 3 numbers).
ClipEncoderConfig read_clip_encoder_config(JsonFields fields);

class ClipEncoder final : public AppearanceEncoder {
 public:
  // Loads the model and runs it once on a blank input to learn the feature
  // size. Throws stegnav::Error naming the file when it is missing, not a
  // readable ONNX model, fails to run on a [1, 3, S, S] input or has no
  // float output; and for a config that does not validate. (OpenCV does not
  // check the input size the file declares: a model with global pooling runs
  // on any size.)
  explicit ClipEncoder(ClipEncoderConfig config);
  ~ClipEncoder() override;
  ClipEncoder(const ClipEncoder&) = delete;
  ClipEncoder& operator=(const ClipEncoder&) = delete;

  // All zero when the clipped box is empty or the mask has no pixel.
  // Not thread-safe (the network keeps its buffers).
  AppearanceFeature encode(const RgbImage& rgb, const Box2i& box, const Mask* mask) override;
  int feature_size() const override { return feature_size_; }
  std::string name() const override { return "clip"; }
  const ClipEncoderConfig& config() const { return config_; }

 private:
  struct Network;
  ClipEncoderConfig config_;
  std::unique_ptr<Network> network_;
  int feature_size_ = 0;
};

}  // namespace stegnav::perception
