#pragma once
// An open-vocabulary detector from a YOLOv8(-World)-style ONNX file, run on
// the CPU through OpenCV DNN: for users who have a model (the default is the
// simulated detector). Decoding, NMS and the box mapping are in
// docs/perception.md ("ONNX detector"). There is no segmentation head: a
// detection's mask is its filled box (the paper gets masks from SAM). The
// mask prototypes of a YOLOv8-seg export (a second output) are ignored.
#include <memory>
#include <string>
#include <vector>

#include "stegnav/core/json_fields.hpp"
#include "stegnav/perception/detection.hpp"

namespace stegnav::perception {

// How the RGB frame is fitted to the network's input.
enum class InputResize {
  letterbox,  // scaled to fit with its aspect ratio kept, centred, padded with grey 114 (Ultralytics)
  stretch,    // scaled to the input size in each direction on its own
};

struct OnnxDetectorConfig {
  std::string model_path;           // the .onnx file; required
  int input_width_px = 640;         // network input width (in pixels), [32, 4096]
  int input_height_px = 640;        // network input height (in pixels), [32, 4096]
  InputResize resize = InputResize::letterbox;  // JSON "letterbox" | "stretch"
  // The vocabulary, in the model's class order (YOLO-World bakes it into the
  // export): exactly one of class_names and class_names_file (one name a
  // line, blank lines skipped) is given.
  std::vector<std::string> class_names;
  std::string class_names_file;     // relative to the working directory
  double confidence_threshold = 0.25;  // least best-class score kept, [0, 1]
  double nms_iou_threshold = 0.45;  // boxes of one class overlapping more are suppressed, [0, 1]
  int max_detections = 100;         // most detections reported a view, >= 1

  // Throws stegnav::Error naming `where` and the field.
  void validate(const std::string& where) const;
};

// Reads the fields of `fields` over the defaults; unknown keys are errors.
// class_names_file is read here, so the returned config has class_names.
OnnxDetectorConfig read_onnx_detector_config(JsonFields fields);

class OnnxDetector : public Detector {
 public:
  // Loads the model. Throws stegnav::Error naming the file when it is
  // missing or not a readable ONNX model, and for a config that does not
  // validate. A class list that does not match the model's output shows at
  // the first detect().
  explicit OnnxDetector(OnnxDetectorConfig config);
  ~OnnxDetector() override;
  OnnxDetector(const OnnxDetector&) = delete;
  OnnxDetector& operator=(const OnnxDetector&) = delete;

  // Reads input.rgb only (no depth, no ground truth). Detections most
  // confident first. Not thread-safe (the network keeps its buffers): one
  // detector a worker. Throws stegnav::Error naming the model and both
  // sizes when the output's shape does not fit the class list.
  std::vector<Detection> detect(const DetectorInput& input) override;

  const OnnxDetectorConfig& config() const { return config_; }

 private:
  struct Network;
  OnnxDetectorConfig config_;
  std::unique_ptr<Network> network_;
};

}  // namespace stegnav::perception
