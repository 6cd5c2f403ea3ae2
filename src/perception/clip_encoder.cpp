#include "stegnav/perception/clip_encoder.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include <nlohmann/json.hpp>

#include "onnx_model.hpp"

namespace stegnav::perception {
namespace {

void l2_normalise(AppearanceFeature* feature) {
  double sum = 0.0;
  for (float v : *feature) sum += static_cast<double>(v) * v;
  if (!(sum > 0.0)) return;
  const float scale = static_cast<float>(1.0 / std::sqrt(sum));
  for (float& v : *feature) v *= scale;
}

void read_triple(JsonFields* fields, const char* key, std::array<double, 3>* value) {
  if (!fields->has(key)) {
    fields->read(key, value);  // marks the (absent) key seen
    return;
  }
  std::vector<double> values;
  fields->read(key, &values);
  if (values.size() != 3) {
    throw Error(cat(fields->where(key), " = ", nlohmann::json(values).dump(), ": must be 3 numbers (r, g, b)"));
  }
  *value = {values[0], values[1], values[2]};
}

// the clipped crop as normalised float RGB, 0 outside the mask, padded to a
// square with 0 and resized to side_px; empty when nothing is left
cv::Mat normalised_square(const RgbImage& rgb, const Box2i& box, const Mask* mask, const ClipEncoderConfig& c) {
  const int x0 = std::max(0, box.x0), y0 = std::max(0, box.y0);
  const int x1 = std::min(rgb.width(), box.x1), y1 = std::min(rgb.height(), box.y1);
  if (x1 <= x0 || y1 <= y0) return {};
  const int width = x1 - x0, height = y1 - y0, side = std::max(width, height);
  cv::Mat square(side, side, CV_32FC3, cv::Scalar(0, 0, 0));
  const int left = (side - width) / 2, top = (side - height) / 2;
  bool any = false;
  for (int y = y0; y < y1; ++y) {
    cv::Vec3f* row = square.ptr<cv::Vec3f>(top + y - y0) + left;
    for (int x = x0; x < x1; ++x) {
      if (mask != nullptr && mask->at(x - box.x0, y - box.y0) == 0) continue;
      any = true;
      const std::uint8_t* p = rgb.pixel(x, y);
      for (int k = 0; k < 3; ++k) row[x - x0][k] = static_cast<float>((p[k] / 255.0 - c.mean_rgb[k]) / c.std_rgb[k]);
    }
  }
  if (!any) return {};
  cv::Mat resized;
  const int interpolation = side > c.input_size_px ? cv::INTER_AREA : cv::INTER_LINEAR;
  cv::resize(square, resized, {c.input_size_px, c.input_size_px}, 0, 0, interpolation);
  return resized;
}

}  // namespace

void ClipEncoderConfig::validate(const std::string& where) const {
  if (model_path.empty()) throw Error(cat(where, ": model_path: required"));
  if (input_size_px < 16 || input_size_px > 1024) {
    throw Error(cat(where, ": input_size_px = ", input_size_px, ": must be in [16, 1024]"));
  }
  for (double s : std_rgb) {
    if (!(s > 0)) throw Error(cat(where, ": std_rgb: every value must be > 0"));
  }
}

ClipEncoderConfig read_clip_encoder_config(JsonFields fields) {
  ClipEncoderConfig c;
  fields.read("model_path", &c.model_path);
  fields.read("input_size_px", &c.input_size_px);
  read_triple(&fields, "mean_rgb", &c.mean_rgb);
  read_triple(&fields, "std_rgb", &c.std_rgb);
  fields.finish();
  c.validate(fields.section());
  return c;
}

struct ClipEncoder::Network {
  cv::dnn::Net net;
  // the first output of the model on one normalised square, L2-normalised
  AppearanceFeature forward(const cv::Mat& square, const std::string& path) {
    const cv::Mat blob = cv::dnn::blobFromImage(square, 1.0, cv::Size(), cv::Scalar(), false, false, CV_32F);
    const std::vector<cv::Mat> outputs = run_onnx_model(&net, blob, path);
    if (outputs.empty() || outputs.front().total() == 0 || outputs.front().type() != CV_32F) {
      throw Error(cat(path, ": clip encoder: the model has no float output"));
    }
    const cv::Mat flat = outputs.front().isContinuous() ? outputs.front() : outputs.front().clone();
    AppearanceFeature feature(flat.ptr<float>(), flat.ptr<float>() + flat.total());
    l2_normalise(&feature);
    return feature;
  }
};

ClipEncoder::ClipEncoder(ClipEncoderConfig config) : config_(std::move(config)) {
  config_.validate("clip encoder");
  network_ = std::make_unique<Network>(Network{load_onnx_model(config_.model_path, "clip encoder")});
  const cv::Mat blank(config_.input_size_px, config_.input_size_px, CV_32FC3, cv::Scalar(0, 0, 0));
  feature_size_ = static_cast<int>(network_->forward(blank, config_.model_path).size());
}

ClipEncoder::~ClipEncoder() = default;

AppearanceFeature ClipEncoder::encode(const RgbImage& rgb, const Box2i& box, const Mask* mask) {
  if (mask != nullptr && (mask->width() != box.width_px() || mask->height() != box.height_px())) {
    throw Error(cat("clip encoder: mask is ", mask->width(), "x", mask->height(), ", box is ", box.width_px(), "x",
                    box.height_px(), ": must match"));
  }
  const cv::Mat square = normalised_square(rgb, box, mask, config_);
  if (square.empty()) return AppearanceFeature(feature_size_, 0.0f);
  AppearanceFeature feature = network_->forward(square, config_.model_path);
  if (static_cast<int>(feature.size()) != feature_size_) {
    throw Error(cat(config_.model_path, ": clip encoder: output size changed from ", feature_size_, " to ",
                    feature.size()));
  }
  return feature;
}

}  // namespace stegnav::perception
