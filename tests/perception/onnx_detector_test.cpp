#include "stegnav/perception/onnx_detector.hpp"

#include <catch2/catch.hpp>
#include <fstream>

#include <nlohmann/json.hpp>

#include "perception/tiny_onnx.hpp"
#include "support/temp_dir.hpp"

namespace stegnav::perception {
namespace {

// The tiny model's anchors (make_tiny_onnx.py, DETECTOR_ANCHORS), on its
// 64 x 64 input: cx, cy, w, h, then the scores of chair, sofa, plant:
//   0: 20, 30, 16, 12   0.90 chair
//   1: 22, 31, 16, 12   0.80 chair, IoU 0.67 with anchor 0: suppressed
//   2: 22, 31, 16, 12   0.70 sofa at the same place: kept (NMS is class-wise)
//   3: 40, 40,  8,  8   0.10 plant: below the threshold
//   4: 48, 36, 10, 20   0.60 plant
// A 128 x 64 frame letterboxed into 64 x 64: scale 0.5, 16 rows of padding
// above, so frame = ((input x), (input y - 16)) / 0.5.
const std::vector<std::string> kClasses = {"chair", "sofa", "plant"};

OnnxDetectorConfig tiny_detector_config(const std::string& model) {
  OnnxDetectorConfig config;
  config.model_path = model;
  config.input_width_px = config.input_height_px = 64;
  config.class_names = kClasses;
  return config;
}

std::vector<Detection> detect_frame(OnnxDetector* detector, int width_px = 128, int height_px = 64) {
  const RgbImage rgb(width_px, height_px, 90);
  DetectorInput input;
  input.rgb = &rgb;
  return detector->detect(input);
}

void check_full_masks(const std::vector<Detection>& detections) {
  for (const Detection& d : detections) {
    REQUIRE(d.mask.width() == d.box.width_px());
    REQUIRE(d.mask.height() == d.box.height_px());
    CHECK(std::all_of(d.mask.values().begin(), d.mask.values().end(), [](std::uint8_t v) { return v == 255; }));
  }
}

// the three detections the default thresholds keep, most confident first
void check_default_detections(const std::vector<Detection>& detections) {
  REQUIRE(detections.size() == 3);
  CHECK(detections[0].category == "chair");
  CHECK(detections[0].confidence == Approx(0.9f));
  CHECK(detections[0].box == Box2i{24, 16, 56, 40});
  CHECK(detections[1].category == "sofa");
  CHECK(detections[1].confidence == Approx(0.7f));
  CHECK(detections[1].box == Box2i{28, 18, 60, 42});
  CHECK(detections[2].category == "plant");
  CHECK(detections[2].confidence == Approx(0.6f));
  CHECK(detections[2].box == Box2i{86, 20, 106, 60});
  check_full_masks(detections);
}

#define STEGNAV_TINY_MODEL(var, kind, file, options)                       \
  const test::TinyModel var = test::make_tiny_onnx(kind, file, options); \
  if (var.path.empty()) {                                  \
    WARN("skipped: " << var.skip_reason);                  \
    return;                                                \
  }

}  // namespace

TEST_CASE("onnx detector decodes the YOLOv8 layout, filters and suppresses", "[perception]") {
  test::TempDir dir;
  STEGNAV_TINY_MODEL(model, "detector", dir.path("tiny.onnx"), "--layout channels_first");
  OnnxDetector detector(tiny_detector_config(model.path));
  check_default_detections(detect_frame(&detector));
  // the same again: nothing is kept between calls
  check_default_detections(detect_frame(&detector));
}

TEST_CASE("onnx detector accepts the transposed layout and YOLOv8-seg outputs", "[perception]") {
  test::TempDir dir;
  STEGNAV_TINY_MODEL(transposed, "detector", dir.path("anchors_first.onnx"), "--layout anchors_first");
  OnnxDetector anchors_first(tiny_detector_config(transposed.path));
  check_default_detections(detect_frame(&anchors_first));
  // 32 mask coefficients an anchor and a prototype output: ignored
  STEGNAV_TINY_MODEL(seg, "detector", dir.path("seg.onnx"), "--seg");
  OnnxDetector with_prototypes(tiny_detector_config(seg.path));
  check_default_detections(detect_frame(&with_prototypes));
}

TEST_CASE("onnx detector thresholds and detection limit change what is kept", "[perception]") {
  test::TempDir dir;
  STEGNAV_TINY_MODEL(model, "detector", dir.path("tiny.onnx"), "");
  SECTION("a lower confidence threshold keeps the faint plant") {
    OnnxDetectorConfig config = tiny_detector_config(model.path);
    config.confidence_threshold = 0.05;
    OnnxDetector detector(config);
    const std::vector<Detection> detections = detect_frame(&detector);
    REQUIRE(detections.size() == 4);
    CHECK(detections[3].category == "plant");
    CHECK(detections[3].confidence == Approx(0.1f));
    CHECK(detections[3].box == Box2i{72, 40, 88, 56});
  }
  SECTION("a loose NMS keeps both overlapping chairs") {
    OnnxDetectorConfig config = tiny_detector_config(model.path);
    config.nms_iou_threshold = 0.7;  // their IoU is 616 / 920 = 0.67
    OnnxDetector detector(config);
    const std::vector<Detection> detections = detect_frame(&detector);
    REQUIRE(detections.size() == 4);
    CHECK(detections[1].category == "chair");
    CHECK(detections[1].confidence == Approx(0.8f));
    CHECK(detections[1].box == Box2i{28, 18, 60, 42});
  }
  SECTION("max_detections keeps the most confident") {
    OnnxDetectorConfig config = tiny_detector_config(model.path);
    config.max_detections = 2;
    OnnxDetector detector(config);
    const std::vector<Detection> detections = detect_frame(&detector);
    REQUIRE(detections.size() == 2);
    CHECK(detections[0].category == "chair");
    CHECK(detections[1].category == "sofa");
  }
}

TEST_CASE("onnx detector maps boxes back from a stretched input", "[perception]") {
  test::TempDir dir;
  STEGNAV_TINY_MODEL(model, "detector", dir.path("tiny.onnx"), "");
  OnnxDetectorConfig config = tiny_detector_config(model.path);
  config.resize = InputResize::stretch;
  OnnxDetector detector(config);
  // 128 x 64 stretched to 64 x 64: x halved, y kept
  const std::vector<Detection> detections = detect_frame(&detector);
  REQUIRE(detections.size() == 3);
  CHECK(detections[0].box == Box2i{24, 24, 56, 36});
  CHECK(detections[2].box == Box2i{86, 26, 106, 46});
  // a 40 x 20 frame letterboxed: scale 1.6, 16 rows of padding above; the
  // plant's x 43..53 / 1.6 = 26.9..33.1 and y (26..46 - 16) / 1.6 = 6.25..18.75
  // become the pixels that cover them
  config.resize = InputResize::letterbox;
  OnnxDetector letterbox(config);
  const std::vector<Detection> small = detect_frame(&letterbox, 40, 20);
  REQUIRE(small.size() == 3);
  CHECK(small[0].box == Box2i{7, 5, 18, 13});  // the chair: x 7.5..17.5, y 5..12.5
  CHECK(small[2].box == Box2i{26, 6, 34, 19});
  // a 32 x 64 frame: scale 1, 16 columns of padding left; the chair
  // (x 12..28 -> -4..12) and the plant (x 43..53 -> 27..37) reach past the
  // frame's sides and are clipped to them
  const std::vector<Detection> portrait = detect_frame(&letterbox, 32, 64);
  REQUIRE(portrait.size() == 3);
  CHECK(portrait[0].box == Box2i{0, 24, 12, 36});
  CHECK(portrait[1].box == Box2i{0, 25, 14, 37});
  CHECK(portrait[2].box == Box2i{27, 26, 32, 46});
  check_full_masks(portrait);
}

TEST_CASE("onnx detector names a missing or unreadable model file", "[perception]") {
  test::TempDir dir;
  const std::string missing = dir.path("missing.onnx");
  CHECK_THROWS_WITH(OnnxDetector(tiny_detector_config(missing)), missing + ": onnx detector: no such file");
  const std::string garbage = dir.path("garbage.onnx");
  std::ofstream(garbage) << "not a model";
  CHECK_THROWS_WITH(OnnxDetector(tiny_detector_config(garbage)),
                    Catch::StartsWith(garbage + ": onnx detector: not a readable ONNX model"));
}

TEST_CASE("onnx detector names both sizes when the class list does not fit the output", "[perception]") {
  test::TempDir dir;
  STEGNAV_TINY_MODEL(model, "detector", dir.path("tiny.onnx"), "");
  OnnxDetectorConfig config = tiny_detector_config(model.path);
  config.class_names = {"chair", "sofa", "plant", "bed", "tv_monitor"};
  OnnxDetector detector(config);
  CHECK_THROWS_WITH(detect_frame(&detector),
                    model.path + ": output of shape [1, 7, 5] does not fit the class list: 5 class names need "
                                 "4 + 5 = 9 values an anchor (rows or columns); read as YOLOv8's "
                                 "[1, 4 + classes, anchors] the model has 3 classes");
  // the seg export counts its mask coefficients apart
  STEGNAV_TINY_MODEL(seg, "detector", dir.path("seg.onnx"), "--seg");
  config = tiny_detector_config(seg.path);
  config.class_names = {"chair", "sofa"};
  OnnxDetector seg_detector(config);
  CHECK_THROWS_WITH(detect_frame(&seg_detector),
                    seg.path + ": output of shape [1, 39, 5] does not fit the class list: 2 class names and 32 mask "
                               "coefficients need 4 + 2 + 32 = 38 values an anchor (rows or columns); read as "
                               "YOLOv8's [1, 4 + classes + 32, anchors] the model has 3 classes");
}

TEST_CASE("onnx detector config is read strictly", "[perception]") {
  test::TempDir dir;
  const auto parse = [](const std::string& text) {
    const nlohmann::json json = nlohmann::json::parse(text);
    return read_onnx_detector_config(JsonFields(json, "det.json"));
  };
  const OnnxDetectorConfig config = parse(R"({"model_path": "m.onnx", "class_names": ["chair", "bed"],
      "input_width_px": 320, "resize": "stretch", "confidence_threshold": 0.4})");
  CHECK(config.model_path == "m.onnx");
  CHECK(config.class_names == std::vector<std::string>{"chair", "bed"});
  CHECK(config.input_width_px == 320);
  CHECK(config.input_height_px == 640);
  CHECK(config.resize == InputResize::stretch);
  CHECK(config.confidence_threshold == 0.4);
  CHECK(config.nms_iou_threshold == OnnxDetectorConfig{}.nms_iou_threshold);

  // a vocabulary file: one name a line, blanks trimmed
  const std::string names = dir.path("classes.txt");
  std::ofstream(names) << "chair\n  coffee table \r\n\nplant\n";
  const OnnxDetectorConfig from_file = parse(cat(R"({"model_path": "m.onnx", "class_names_file": ")", names, "\"}"));
  CHECK(from_file.class_names == std::vector<std::string>{"chair", "coffee table", "plant"});

  CHECK_THROWS_WITH(parse(R"({"model_path": "m.onnx", "class_names": ["a"], "nms_iou": 0.5})"),
                    "det.json: nms_iou: unknown field");
  CHECK_THROWS_WITH(parse(R"({"class_names": ["a"]})"), "det.json: model_path: required");
  CHECK_THROWS_WITH(parse(R"({"model_path": "m.onnx"})"),
                    "det.json: class_names: empty: give class_names or class_names_file");
  CHECK_THROWS_WITH(parse(cat(R"({"model_path": "m.onnx", "class_names": ["a"], "class_names_file": ")", names, "\"}")),
                    "det.json: class_names and class_names_file: give one, not both");
  CHECK_THROWS_WITH(parse(R"({"model_path": "m.onnx", "class_names_file": "/nonexistent/classes.txt"})"),
                    "/nonexistent/classes.txt: cannot open file");
  CHECK_THROWS_WITH(parse(R"({"model_path": "m.onnx", "class_names": ["a"], "resize": "crop"})"),
                    "det.json: resize = \"crop\": must be \"letterbox\" or \"stretch\"");
  CHECK_THROWS_WITH(parse(R"({"model_path": "m.onnx", "class_names": ["a"], "confidence_threshold": 1.5})"),
                    "det.json: confidence_threshold = 1.5: must be in [0, 1]");
  CHECK_THROWS_WITH(parse(R"({"model_path": "m.onnx", "class_names": ["a"], "input_width_px": 16})"),
                    "det.json: input_width_px = 16: must be in [32, 4096]");
  CHECK_THROWS_WITH(parse(R"({"model_path": "m.onnx", "class_names": ["a"], "max_detections": 0})"),
                    "det.json: max_detections = 0: must be >= 1");
}

}  // namespace stegnav::perception
