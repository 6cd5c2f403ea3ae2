#include "stegnav/perception/onnx_detector.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <opencv2/imgproc.hpp>

#include "onnx_model.hpp"

namespace stegnav::perception {
namespace {

// one name a line; surrounding blanks and blank lines skipped
std::vector<std::string> read_class_names(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(cat(path, ": cannot open file"));
  std::vector<std::string> names;
  std::string line;
  while (std::getline(in, line)) {
    const size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos) continue;
    const size_t last = line.find_last_not_of(" \t\r");
    names.push_back(line.substr(first, last - first + 1));
  }
  if (names.empty()) throw Error(cat(path, ": no class names"));
  return names;
}

// How the frame sits in the network's input: input = frame * scale + offset.
struct InputPlacement {
  double scale_x = 1.0, scale_y = 1.0;  // input pixels a frame pixel
  int left_px = 0, top_px = 0;          // padding before the frame (letterbox)
};

// The frame fitted to the input size (RGB, 8 bits) and where it went.
cv::Mat fit_to_input(const RgbImage& rgb, const OnnxDetectorConfig& c, InputPlacement* placement) {
  const cv::Mat frame(rgb.height(), rgb.width(), CV_8UC3, const_cast<std::uint8_t*>(rgb.data()));
  cv::Mat input(c.input_height_px, c.input_width_px, CV_8UC3, cv::Scalar(114, 114, 114));
  int width = c.input_width_px, height = c.input_height_px;
  if (c.resize == InputResize::letterbox) {
    const double scale = std::min(double(c.input_width_px) / rgb.width(), double(c.input_height_px) / rgb.height());
    width = std::clamp(static_cast<int>(std::lround(rgb.width() * scale)), 1, c.input_width_px);
    height = std::clamp(static_cast<int>(std::lround(rgb.height() * scale)), 1, c.input_height_px);
    placement->left_px = (c.input_width_px - width) / 2;
    placement->top_px = (c.input_height_px - height) / 2;
  }
  placement->scale_x = double(width) / rgb.width();
  placement->scale_y = double(height) / rgb.height();
  cv::Mat target = input(cv::Rect(placement->left_px, placement->top_px, width, height));
  cv::resize(frame, target, target.size(), 0, 0, cv::INTER_LINEAR);
  return input;
}

// The output [1, 4 + C (+ mask coefficients), N] or [1, N, 4 + C (+ ...)]
// read anchor by anchor.
struct OutputTable {
  const float* data = nullptr;
  int anchors = 0;
  int values = 0;              // values an anchor: 4 + classes (+ mask coefficients)
  bool channels_first = true;  // YOLOv8's [1, values, anchors]
  float at(int anchor, int value) const {
    return channels_first ? data[static_cast<size_t>(value) * anchors + anchor]
                          : data[static_cast<size_t>(anchor) * values + value];
  }
};

OutputTable output_table(const std::vector<cv::Mat>& outputs, size_t classes, const std::string& path) {
  // the detections are the one 3-D output; a 4-D one is YOLOv8-seg's mask prototypes
  const cv::Mat* table = nullptr;
  int mask_coefficients = 0;
  for (const cv::Mat& output : outputs) {
    if (output.dims == 3) {
      if (table != nullptr) throw Error(cat(path, ": more than one output of three dimensions"));
      table = &output;
    } else if (output.dims == 4 && output.size[0] == 1) {
      mask_coefficients = output.size[1];
    }
  }
  if (table == nullptr || table->size[0] != 1 || table->type() != CV_32F || !table->isContinuous()) {
    throw Error(cat(path, ": no float output of shape [1, 4 + classes, anchors] (outputs: ",
                    outputs.empty() ? std::string("none") : shape_text(outputs.front()),
                    outputs.size() > 1 ? ", ..." : "", ")"));
  }
  const int expected = 4 + static_cast<int>(classes) + mask_coefficients;
  const int rows = table->size[1], columns = table->size[2];
  OutputTable result;
  result.data = table->ptr<float>();
  result.values = expected;
  if (rows == expected) {  // YOLOv8's layout first when both fit (a square output)
    result.channels_first = true;
    result.anchors = columns;
  } else if (columns == expected) {
    result.channels_first = false;
    result.anchors = rows;
  } else {
    // names both sizes: what the class list needs, and what the model has when
    // read in YOLOv8's layout
    const std::string coefficients = mask_coefficients > 0 ? cat(" and ", mask_coefficients, " mask coefficients") : "";
    const std::string sum = mask_coefficients > 0 ? cat(" + ", mask_coefficients) : "";
    const int model_classes = rows - 4 - mask_coefficients;
    throw Error(cat(path, ": output of shape ", shape_text(*table), " does not fit the class list: ", classes,
                    " class names", coefficients, " need 4 + ", classes, sum, " = ", expected,
                    " values an anchor (rows or columns)",
                    model_classes > 0 ? cat("; read as YOLOv8's [1, 4 + classes", sum, ", anchors] the model has ",
                                            model_classes, " classes")
                                      : std::string()));
  }
  return result;
}

struct Candidate {
  int class_index = 0;
  float score = 0.0f;
  cv::Rect2d box_px;  // frame pixels, clipped to the frame
};

// the best class of every anchor scoring at least the threshold, its box
// mapped back to the frame
std::vector<Candidate> decode(const OutputTable& table, int classes, const InputPlacement& placement, int width,
                              int height, double threshold) {
  std::vector<Candidate> candidates;
  for (int n = 0; n < table.anchors; ++n) {
    int best = 0;
    for (int k = 1; k < classes; ++k) {
      if (table.at(n, 4 + k) > table.at(n, 4 + best)) best = k;
    }
    const float score = table.at(n, 4 + best);
    if (!(score >= threshold)) continue;  // also drops NaN
    const double cx = table.at(n, 0), cy = table.at(n, 1), w = table.at(n, 2), h = table.at(n, 3);
    const double x0 = std::clamp((cx - w / 2 - placement.left_px) / placement.scale_x, 0.0, double(width));
    const double x1 = std::clamp((cx + w / 2 - placement.left_px) / placement.scale_x, 0.0, double(width));
    const double y0 = std::clamp((cy - h / 2 - placement.top_px) / placement.scale_y, 0.0, double(height));
    const double y1 = std::clamp((cy + h / 2 - placement.top_px) / placement.scale_y, 0.0, double(height));
    if (!(x1 > x0 && y1 > y0)) continue;
    candidates.push_back({best, score, cv::Rect2d(x0, y0, x1 - x0, y1 - y0)});
  }
  return candidates;
}

// non-maximum suppression within each class
std::vector<Candidate> suppress(const std::vector<Candidate>& candidates, const OnnxDetectorConfig& c) {
  std::map<int, std::vector<const Candidate*>> by_class;
  for (const Candidate& candidate : candidates) by_class[candidate.class_index].push_back(&candidate);
  std::vector<Candidate> kept;
  for (const auto& [class_index, members] : by_class) {
    std::vector<cv::Rect2d> boxes;
    std::vector<float> scores;
    for (const Candidate* member : members) {
      boxes.push_back(member->box_px);
      scores.push_back(member->score);
    }
    std::vector<int> indices;
    cv::dnn::NMSBoxes(boxes, scores, static_cast<float>(c.confidence_threshold),
                      static_cast<float>(c.nms_iou_threshold), indices);
    for (int index : indices) kept.push_back(*members[index]);
  }
  // most confident first; ties by class and position, so the order is deterministic
  std::sort(kept.begin(), kept.end(), [](const Candidate& a, const Candidate& b) {
    if (a.score != b.score) return a.score > b.score;
    if (a.class_index != b.class_index) return a.class_index < b.class_index;
    if (a.box_px.x != b.box_px.x) return a.box_px.x < b.box_px.x;
    return a.box_px.y < b.box_px.y;
  });
  if (kept.size() > static_cast<size_t>(c.max_detections)) kept.resize(c.max_detections);
  return kept;
}

InputResize parse_resize(const std::string& name, const JsonFields& fields) {
  if (name == "letterbox") return InputResize::letterbox;
  if (name == "stretch") return InputResize::stretch;
  throw Error(cat(fields.where("resize"), " = \"", name, "\": must be \"letterbox\" or \"stretch\""));
}

}  // namespace

void OnnxDetectorConfig::validate(const std::string& where) const {
  const auto require = [&](bool ok, const char* field, double value, const char* requirement) {
    if (!ok) throw Error(cat(where, ": ", field, " = ", value, ": must be ", requirement));
  };
  if (model_path.empty()) throw Error(cat(where, ": model_path: required"));
  require(input_width_px >= 32 && input_width_px <= 4096, "input_width_px", input_width_px, "in [32, 4096]");
  require(input_height_px >= 32 && input_height_px <= 4096, "input_height_px", input_height_px, "in [32, 4096]");
  if (class_names.empty()) throw Error(cat(where, ": class_names: empty: give class_names or class_names_file"));
  for (const std::string& name : class_names) {
    if (name.empty()) throw Error(cat(where, ": class_names: an empty name"));
  }
  require(confidence_threshold >= 0 && confidence_threshold <= 1, "confidence_threshold", confidence_threshold,
          "in [0, 1]");
  require(nms_iou_threshold >= 0 && nms_iou_threshold <= 1, "nms_iou_threshold", nms_iou_threshold, "in [0, 1]");
  require(max_detections >= 1, "max_detections", max_detections, ">= 1");
}

OnnxDetectorConfig read_onnx_detector_config(JsonFields fields) {
  OnnxDetectorConfig c;
  fields.read("model_path", &c.model_path);
  fields.read("input_width_px", &c.input_width_px);
  fields.read("input_height_px", &c.input_height_px);
  std::string resize = "letterbox";
  fields.read("resize", &resize);
  c.resize = parse_resize(resize, fields);
  fields.read("class_names", &c.class_names);
  fields.read("class_names_file", &c.class_names_file);
  fields.read("confidence_threshold", &c.confidence_threshold);
  fields.read("nms_iou_threshold", &c.nms_iou_threshold);
  fields.read("max_detections", &c.max_detections);
  fields.finish();
  if (!c.class_names_file.empty()) {
    if (!c.class_names.empty()) {
      throw Error(cat(fields.section(), ": class_names and class_names_file: give one, not both"));
    }
    c.class_names = read_class_names(c.class_names_file);
  }
  c.validate(fields.section());
  return c;
}

struct OnnxDetector::Network {
  cv::dnn::Net net;
};

OnnxDetector::OnnxDetector(OnnxDetectorConfig config) : config_(std::move(config)) {
  config_.validate("onnx detector");
  network_ = std::make_unique<Network>(Network{load_onnx_model(config_.model_path, "onnx detector")});
}

OnnxDetector::~OnnxDetector() = default;

std::vector<Detection> OnnxDetector::detect(const DetectorInput& input) {
  if (input.rgb == nullptr || input.rgb->empty()) throw Error("onnx detector: needs an RGB image");
  const RgbImage& rgb = *input.rgb;
  // fit, blob (RGB as is, scaled to [0, 1]), forward
  InputPlacement placement;
  const cv::Mat fitted = fit_to_input(rgb, config_, &placement);
  const cv::Mat blob = cv::dnn::blobFromImage(fitted, 1.0 / 255.0, cv::Size(), cv::Scalar(), false, false, CV_32F);
  const std::vector<cv::Mat> outputs = run_onnx_model(&network_->net, blob, config_.model_path);
  // decode, confidence filter, class-wise NMS
  const OutputTable table = output_table(outputs, config_.class_names.size(), config_.model_path);
  const int classes = static_cast<int>(config_.class_names.size());
  const std::vector<Candidate> kept = suppress(
      decode(table, classes, placement, rgb.width(), rgb.height(), config_.confidence_threshold), config_);
  // integer boxes covering the float ones; the mask is the filled box
  std::vector<Detection> detections;
  for (const Candidate& candidate : kept) {
    Detection detection;
    detection.category = config_.class_names[candidate.class_index];
    detection.confidence = std::clamp(candidate.score, 0.0f, 1.0f);
    detection.box = Box2i{static_cast<int>(std::floor(candidate.box_px.x)), static_cast<int>(std::floor(candidate.box_px.y)),
                          static_cast<int>(std::ceil(candidate.box_px.x + candidate.box_px.width)),
                          static_cast<int>(std::ceil(candidate.box_px.y + candidate.box_px.height))};
    detection.box.x1 = std::min(detection.box.x1, rgb.width());
    detection.box.y1 = std::min(detection.box.y1, rgb.height());
    if (detection.box.empty()) continue;
    detection.mask = Mask(detection.box.width_px(), detection.box.height_px(), 255);
    detections.push_back(std::move(detection));
  }
  return detections;
}

}  // namespace stegnav::perception
