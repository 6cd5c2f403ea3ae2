#include "stegnav/perception/calibrated_detector.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

#include "stegnav/core/config_fields.hpp"
#include "stegnav/core/json_fields.hpp"
#include "stegnav/perception/detector_config.hpp"

namespace stegnav::perception {
namespace {

// A synthetic view of size_px square at HFOV 90: squares of instances at a
// depth on an empty background (or on a wall of instance 1).
struct View {
  Camera camera;
  DepthImage depth;
  InstanceImage instance;
  std::unordered_map<InstanceId, std::string> categories;

  explicit View(int size_px, double hfov_deg = 90.0) : depth(size_px, size_px), instance(size_px, size_px) {
    camera.intrinsics.width_px = camera.intrinsics.height_px = size_px;
    camera.intrinsics.hfov_deg = hfov_deg;
  }
  // a square seen under `side_deg` degrees, its top-left corner at (fx, fy) of the frame
  void add_square(std::uint32_t id, const std::string& category, double side_deg, double fx, double fy,
                  float depth_m) {
    const int n = instance.width();
    const int side = std::max(1, static_cast<int>(std::lround(side_deg / camera.intrinsics.hfov_deg * n)));
    const int x0 = static_cast<int>(fx * n), y0 = static_cast<int>(fy * n);
    for (int y = y0; y < std::min(n, y0 + side); ++y) {
      for (int x = x0; x < std::min(n, x0 + side); ++x) {
        instance.at(x, y) = id;
        depth.at(x, y) = depth_m;
      }
    }
    categories[InstanceId{id}] = category;
  }
  void fill_wall(std::uint32_t id, float depth_m) {
    for (int y = 0; y < instance.height(); ++y) {
      for (int x = 0; x < instance.width(); ++x) {
        if (instance.at(x, y) == 0) {
          instance.at(x, y) = id;
          depth.at(x, y) = depth_m;
        }
      }
    }
    categories[InstanceId{id}] = "wall";
  }
  DetectorInput input(std::uint64_t seed, std::uint32_t step, std::uint64_t scene = 11) const {
    DetectorInput in;
    in.depth = &depth;
    in.instance = &instance;
    in.instance_category = &categories;
    in.camera = &camera;
    in.noise = NoiseKey{seed, 0, step, 0, scene};
    return in;
  }
};

CalibratedDetectorConfig quiet() {
  CalibratedDetectorConfig config;
  config.false_positive_cell_rate = 0.0;
  config.erode_deg = 0.0;
  config.box_bias_sd = config.box_jitter_sd = 0.0;
  config.bleed_share = config.cut_share = 0.0;
  config.split_probability = config.merge_probability = 0.0;
  return config;
}

// a grid of many small instances of `category`, each its own traits
View grid_view(int size_px, const std::string& category, double side_deg, float depth_m) {
  View view(size_px);
  std::uint32_t id = 10;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) view.add_square(id++, category, side_deg, 0.02 + i * 0.16, 0.02 + j * 0.16, depth_m);
  }
  return view;
}

// share of (instance, step) pairs detected, over `steps` views
double detection_rate(CalibratedDetector* detector, const View& view, int steps) {
  int hits = 0;
  for (int step = 0; step < steps; ++step) hits += static_cast<int>(detector->detect(view.input(1, step)).size());
  return static_cast<double>(hits) / (steps * static_cast<double>(view.categories.size()));
}

}  // namespace

TEST_CASE("calibrated detector: the same angular size is found as often at 256 and 1280 pixels", "[perception]") {
  CalibratedDetector detector(quiet(), default_vocabulary());
  for (double side_deg : {3.0, 6.0, 12.0}) {
    INFO("side " << side_deg << " degrees");
    const View low = grid_view(256, "chair", side_deg, 2.0f);
    const View high = grid_view(1280, "chair", side_deg, 2.0f);
    const double a = detection_rate(&detector, low, 40), b = detection_rate(&detector, high, 40);
    CHECK(a == Approx(b).margin(0.06));
  }
  // and the rate rises with size
  CHECK(detection_rate(&detector, grid_view(256, "chair", 3.0, 2.0f), 40) <
        detection_rate(&detector, grid_view(256, "chair", 12.0, 2.0f), 40));
}

TEST_CASE("calibrated detector: an instance missed in one view is mostly missed in the next", "[perception]") {
  CalibratedDetector detector(quiet(), default_vocabulary());
  const View view = grid_view(256, "chair", 5.0, 2.5f);
  // per instance, its detections over 30 views
  std::map<int, std::vector<bool>> seen;
  const Box2i none{};
  (void)none;
  for (int step = 0; step < 30; ++step) {
    std::vector<bool> found(36, false);
    for (const Detection& d : detector.detect(view.input(3, static_cast<std::uint32_t>(step)))) {
      // the square a detection covers: by its box's top-left cell
      const int i = std::clamp(static_cast<int>(std::lround((d.box.x0 / 256.0 - 0.02) / 0.16)), 0, 5);
      const int j = std::clamp(static_cast<int>(std::lround((d.box.y0 / 256.0 - 0.02) / 0.16)), 0, 5);
      found[static_cast<size_t>(i * 6 + j)] = true;
    }
    for (int k = 0; k < 36; ++k) seen[k].push_back(found[static_cast<size_t>(k)]);
  }
  int misses = 0, pairs = 0, missed_again = 0;
  for (const auto& [k, row] : seen) {
    for (size_t s = 0; s + 1 < row.size(); ++s) {
      misses += row[s] ? 0 : 1;
      if (!row[s]) {
        ++pairs;
        missed_again += row[s + 1] ? 0 : 1;
      }
    }
  }
  const double miss_rate = static_cast<double>(misses) / (36.0 * 29.0);
  INFO("miss rate " << miss_rate << ", missed again " << missed_again << " of " << pairs);
  REQUIRE(miss_rate > 0.1);
  REQUIRE(miss_rate < 0.9);
  CHECK(static_cast<double>(missed_again) / pairs >= 0.6);
  CHECK(static_cast<double>(missed_again) / pairs > miss_rate + 0.15);  // not independent draws
}

TEST_CASE("calibrated detector: a look-alike label is the instance's own, view after view", "[perception]") {
  CalibratedDetectorConfig config = quiet();
  config.instance_sd = 0.0;
  config.size_half_deg = 1.0;  // all detected
  config.confusions = {{"armchair", {{"chair", 0.5}}}};
  CalibratedDetector detector(config, default_vocabulary());
  const View view = grid_view(256, "armchair", 10.0, 2.0f);
  int confused_instances = 0;
  for (std::uint32_t id = 10; id < 46; ++id) {
    const InstanceTraits t = detector.traits(view.input(5, 0).noise, id, "armchair");
    CHECK((t.lookalike.empty() || t.lookalike == "chair"));
    confused_instances += t.lookalike.empty() ? 0 : 1;
  }
  CHECK(confused_instances > 8);
  CHECK(confused_instances < 28);
  // the labels a view reports: "chair" only for the look-alike instances
  int chair = 0, total = 0;
  for (std::uint32_t step = 0; step < 20; ++step) {
    for (const Detection& d : detector.detect(view.input(5, step))) {
      CHECK((d.category == "armchair" || d.category == "chair"));
      chair += d.category == "chair" ? 1 : 0;
      ++total;
    }
  }
  const double expected = confused_instances / 36.0 * config.confusion_persistence;
  CHECK(static_cast<double>(chair) / total == Approx(expected).margin(0.08));
}

TEST_CASE("calibrated detector: the vocabulary is the config's; other categories are never reported", "[perception]") {
  CalibratedDetectorConfig config = quiet();
  config.size_half_deg = 0.5;
  CalibratedDetector detector(config, {"chair", "sofa"});
  View view(256);
  view.add_square(3, "chair", 20.0, 0.1, 0.1, 2.0f);
  view.add_square(4, "teapot", 20.0, 0.5, 0.5, 2.0f);
  int chairs = 0;
  for (std::uint32_t step = 0; step < 20; ++step) {
    for (const Detection& d : detector.detect(view.input(2, step))) {
      CHECK(d.category == "chair");
      ++chairs;
    }
  }
  CHECK(chairs > 10);
}

TEST_CASE("calibrated detector: false positives are spots of the wall, the same label from every view", "[perception]") {
  CalibratedDetectorConfig config = quiet();
  config.false_positive_cell_rate = 0.3;
  config.false_positive_view_probability = 1.0;
  config.false_positive_min_size_deg = 1.0;
  CalibratedDetector detector(config, default_vocabulary());
  // a wall 3 m ahead; the camera slides sideways along it, view to view
  std::map<std::pair<long, long>, std::string> label_of_cell;
  int spots = 0, agreeing = 0;
  for (int k = 0; k < 8; ++k) {
    View view(256);
    view.camera.pose.position_m = Vec3f(0.2f * k, 1.5f, 0.0f);
    view.fill_wall(1, 3.0f);
    for (const Detection& d : detector.detect(view.input(9, static_cast<std::uint32_t>(k)))) {
      // the world x and y of the box centre on the wall, by its 0.5 m cell
      // (boxes cut by the frame's edge have their centre off the spot: left out)
      if (d.box.x0 == 0 || d.box.x1 == 256 || d.box.y0 == 0 || d.box.y1 == 256) continue;
      const double cx = 0.5 * (d.box.x0 + d.box.x1), cy = 0.5 * (d.box.y0 + d.box.y1);
      const double f = view.camera.intrinsics.focal_px();
      const double x_m = view.camera.pose.position_m.x() + (cx - 128.0) / f * 3.0;
      const double y_m = view.camera.pose.position_m.y() - (cy - 128.0) / f * 3.0;
      const std::pair<long, long> cell{static_cast<long>(std::floor(x_m / config.false_positive_cell_m)),
                                       static_cast<long>(std::floor(y_m / config.false_positive_cell_m))};
      ++spots;
      const auto [it, fresh] = label_of_cell.emplace(cell, d.category);
      agreeing += fresh || it->second == d.category ? 1 : 0;
      CHECK(detector.in_vocabulary(d.category));
    }
  }
  CHECK(spots > 8);
  // a spot seen again reads the same
  CHECK(static_cast<double>(agreeing) / spots > 0.9);
}

TEST_CASE("calibrated detector: the same key gives the same detections", "[perception]") {
  CalibratedDetector detector(CalibratedDetectorConfig{}, default_vocabulary());
  View view = grid_view(256, "chair", 6.0, 2.0f);
  view.fill_wall(1, 4.0f);
  const auto a = detector.detect(view.input(4, 2));
  const auto b = detector.detect(view.input(4, 2));
  REQUIRE(a.size() == b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    CHECK(a[i].category == b[i].category);
    CHECK(a[i].confidence == b[i].confidence);
    CHECK(a[i].box.x0 == b[i].box.x0);
    CHECK(a[i].mask.values() == b[i].mask.values());
  }
}

TEST_CASE("calibrated detector: an occluded instance may come out in pieces, touching twins as one", "[perception]") {
  CalibratedDetectorConfig config = quiet();
  config.size_half_deg = 0.5;
  config.instance_sd = 0.0;
  config.split_probability = 1.0;
  CalibratedDetector split(config, default_vocabulary());
  View pieces(256);
  pieces.add_square(7, "sofa", 10.0, 0.1, 0.4, 2.0f);
  pieces.add_square(7, "sofa", 10.0, 0.5, 0.4, 2.0f);  // the same instance, the other side of an occluder
  int two = 0;
  for (std::uint32_t step = 0; step < 20; ++step) two += split.detect(pieces.input(1, step)).size() == 2 ? 1 : 0;
  CHECK(two >= 15);

  config.split_probability = 0.0;
  config.merge_probability = 1.0;
  config.max_recall = 1.0;
  config.view_sd = 0.0;
  CalibratedDetector merge(config, default_vocabulary());
  View twins(256);
  twins.add_square(8, "chair", 10.0, 0.3, 0.4, 2.0f);
  twins.add_square(9, "chair", 10.0, 0.3 + 10.0 / 90.0, 0.4, 2.0f);  // side by side, touching
  int one = 0;
  for (std::uint32_t step = 0; step < 20; ++step) {
    const auto found = merge.detect(twins.input(1, step));
    if (found.size() == 1) {
      ++one;
      CHECK(found[0].box.width_px() > 50);  // both chairs' width
    }
  }
  CHECK(one >= 15);
}

TEST_CASE("detector config: model, vocabulary and a bad table are read strictly, naming the field", "[perception]") {
  const auto read = [](const char* text) {
    const nlohmann::json json = nlohmann::json::parse(text);
    JsonFields fields(json, "det.json");
    DetectorConfig config;
    read_config_fields(&fields, &config);
    config.validate("det.json");
    return config;
  };
  CHECK(read("{}").model == "calibrated");
  CHECK(read(R"({"model": "oracle-masks"})").is_oracle_masks());
  CHECK_THROWS_WITH(read(R"({"model": "yolo"})"), Catch::Contains("model") && Catch::Contains("oracle-masks"));
  CHECK_THROWS_WITH(read(R"({"calibrated": {"confusions": {"chair": {"teapot": 0.1}}}})"),
                    Catch::Contains("det.json: calibrated: confusions.chair: \"teapot\" is not a known category"));
  CHECK_THROWS_WITH(read(R"({"calibrated": {"confusions": {"chair": {"stool": 0.7, "sofa": 0.6}}}})"),
                    Catch::Contains("confusions.chair: probabilities sum to 1.3: must be <= 1"));
  CHECK_THROWS_WITH(read(R"({"calibrated": {"max_recall": 1.5}})"), Catch::Contains("max_recall = 1.5: must be in [0, 1]"));
  CHECK_THROWS_WITH(read(R"({"vocabulary": ["chair", "chair"]})"), Catch::Contains("\"chair\" twice"));
  CHECK_THROWS_WITH(read(R"({"vocabulary": ["chair", "wall"]})"), Catch::Contains("\"wall\" is structural"));
  CHECK_THROWS_WITH(read(R"({"calibrated": {"sizehalf": 3}})"), Catch::Contains("sizehalf"));
  // a smaller vocabulary keeps the default tables (their other entries are ignored)
  CHECK(read(R"({"vocabulary": ["chair"]})").vocabulary.size() == 1);
}

}  // namespace stegnav::perception
