#include "stegnav/perception/simulated_detector.hpp"

#include <catch2/catch.hpp>

namespace stegnav::perception {
namespace {

// A synthetic view: a square of instance `id` (side side_px, top-left at
// (x0, y0)) at depth depth_m on an empty background.
struct SyntheticView {
  RgbImage rgb;
  DepthImage depth;
  InstanceImage instance;
  std::unordered_map<InstanceId, std::string> categories;

  SyntheticView(int size_px, int side_px, float depth_m, const std::string& category,
                int x0 = 0, int y0 = 0, std::uint32_t id = 5)
      : rgb(size_px, size_px), depth(size_px, size_px), instance(size_px, size_px) {
    for (int y = y0; y < y0 + side_px; ++y) {
      for (int x = x0; x < x0 + side_px; ++x) {
        instance.at(x, y) = id;
        depth.at(x, y) = depth_m;
      }
    }
    categories[InstanceId{id}] = category;
  }

  DetectorInput input(std::uint64_t seed, std::uint32_t step = 0, std::uint32_t view = 0) const {
    DetectorInput in;
    in.rgb = &rgb;
    in.depth = &depth;
    in.instance = &instance;
    in.instance_category = &categories;
    in.noise = NoiseKey{seed, 3, step, view};
    return in;
  }
};

SimulatedDetectorConfig quiet_config() {
  SimulatedDetectorConfig config;
  config.false_positives_per_view = 0.0;
  config.erode_px = 0;
  return config;
}

const std::vector<std::string> kVocabulary = {"chair", "stool", "armchair", "sofa", "wall", "floor"};

// share of `trials` seeds in which the square is detected (with any label)
double detection_rate(SimulatedDetector* detector, const SyntheticView& view, int trials) {
  int hits = 0;
  for (int seed = 0; seed < trials; ++seed) hits += detector->detect(view.input(seed)).empty() ? 0 : 1;
  return static_cast<double>(hits) / trials;
}

}  // namespace

TEST_CASE("detection probability rises with area and falls with distance", "[perception]") {
  SimulatedDetector detector(quiet_config(), kVocabulary);
  const int trials = 600;
  std::vector<double> by_area;
  for (int side : {6, 12, 20, 40}) {
    const SyntheticView view(64, side, 2.0f, "chair", 8, 8);
    by_area.push_back(detection_rate(&detector, view, trials));
    // the empirical rate follows the model
    CHECK(by_area.back() == Approx(detector.detection_probability(side * side, 2.0)).margin(0.07));
  }
  for (size_t i = 1; i < by_area.size(); ++i) CHECK(by_area[i] > by_area[i - 1] - 0.02);
  CHECK(by_area.back() - by_area.front() > 0.5);

  std::vector<double> by_depth;
  for (float depth_m : {1.0f, 3.0f, 6.0f, 9.0f}) {
    const SyntheticView view(64, 20, depth_m, "chair", 8, 8);
    by_depth.push_back(detection_rate(&detector, view, trials));
  }
  for (size_t i = 1; i < by_depth.size(); ++i) CHECK(by_depth[i] < by_depth[i - 1] + 0.02);
  CHECK(by_depth.front() - by_depth.back() > 0.5);
}

TEST_CASE("simulated detections are deterministic for a noise key", "[perception]") {
  SimulatedDetectorConfig config;
  config.false_positives_per_view = 2.0;
  SimulatedDetector detector(config, kVocabulary);
  const SyntheticView view(64, 16, 2.5f, "chair", 10, 20);
  int differing = 0;
  for (std::uint32_t step = 0; step < 20; ++step) {
    const auto a = detector.detect(view.input(7, step, 1));
    const auto b = detector.detect(view.input(7, step, 1));
    REQUIRE(a.size() == b.size());
    for (size_t i = 0; i < a.size(); ++i) {
      CHECK(a[i].category == b[i].category);
      CHECK(a[i].confidence == b[i].confidence);
      CHECK(a[i].box == b[i].box);
      CHECK(a[i].mask == b[i].mask);
    }
    const auto c = detector.detect(view.input(8, step, 1));
    if (c.size() != a.size() || (!c.empty() && !(c[0].box == a[0].box))) ++differing;
  }
  CHECK(differing > 0);  // another seed is another draw
}

TEST_CASE("look-alike categories are confused at the configured rate", "[perception]") {
  SimulatedDetectorConfig config = quiet_config();
  config.miss_rate = 0.0;
  config.area_half_px = 1.0;  // a 20x20 square at 2 m is (almost) always seen
  config.confusions = {{"chair", {{"stool", 0.2}, {"armchair", 0.1}}}};
  SimulatedDetector detector(config, kVocabulary);
  const SyntheticView view(64, 20, 2.0f, "chair", 8, 8);
  const int trials = 3000;
  int stool = 0, armchair = 0, chair = 0;
  for (int seed = 0; seed < trials; ++seed) {
    for (const Detection& d : detector.detect(view.input(seed))) {
      stool += d.category == "stool";
      armchair += d.category == "armchair";
      chair += d.category == "chair";
    }
  }
  CHECK(stool + armchair + chair == trials);
  CHECK(stool / double(trials) == Approx(0.2).margin(0.025));
  CHECK(armchair / double(trials) == Approx(0.1).margin(0.02));

  // a confusion into a category outside the scene's vocabulary keeps the true label
  SimulatedDetector narrow(config, {"chair"});
  for (int seed = 0; seed < 200; ++seed) {
    for (const Detection& d : narrow.detect(view.input(seed))) CHECK(d.category == "chair");
  }
}

TEST_CASE("masks are eroded by the configured pixels", "[perception]") {
  SimulatedDetectorConfig config = quiet_config();
  config.miss_rate = 0.0;
  config.area_half_px = 1.0;
  config.erode_px = 3;
  SimulatedDetector detector(config, kVocabulary);

  const SyntheticView inside(64, 20, 2.0f, "sofa", 10, 12);
  const auto detections = detector.detect(inside.input(1));
  REQUIRE(detections.size() == 1);
  const Detection& d = detections[0];
  CHECK(d.category == "sofa");
  CHECK(d.box == Box2i{10, 12, 30, 32});
  REQUIRE(d.mask.width() == 20);
  REQUIRE(d.mask.height() == 20);
  int set = 0;
  for (int y = 0; y < 20; ++y) {
    for (int x = 0; x < 20; ++x) {
      const bool expected = x >= 3 && x < 17 && y >= 3 && y < 17;
      CHECK((d.mask.at(x, y) != 0) == expected);
      set += d.mask.at(x, y) != 0;
    }
  }
  CHECK(set == 14 * 14);

  // a square cut by the frame edge keeps its mask up to the edge
  const SyntheticView edge(64, 20, 2.0f, "sofa", 0, 0);
  const auto at_edge = detector.detect(edge.input(1));
  REQUIRE(at_edge.size() == 1);
  CHECK(at_edge[0].mask.at(0, 0) == 255);
  CHECK(at_edge[0].mask.at(16, 16) == 255);
  CHECK(at_edge[0].mask.at(17, 0) == 0);

  // an object thinner than the erosion is dropped (no mask, no detection)
  const SyntheticView thin(64, 5, 2.0f, "sofa", 20, 20);
  CHECK(detector.detect(thin.input(1)).empty());
}

TEST_CASE("false positives appear at the configured rate with vocabulary labels", "[perception]") {
  SimulatedDetectorConfig config = quiet_config();
  config.false_positives_per_view = 0.5;
  SimulatedDetector detector(config, kVocabulary);
  const SyntheticView empty(64, 0, 0.0f, "chair");
  const int trials = 4000;
  int count = 0;
  for (int seed = 0; seed < trials; ++seed) {
    for (const Detection& d : detector.detect(empty.input(seed))) {
      ++count;
      CHECK(d.category != "wall");
      CHECK(d.category != "floor");
      CHECK(std::find(kVocabulary.begin(), kVocabulary.end(), d.category) != kVocabulary.end());
      CHECK(d.box.x0 >= 0);
      CHECK(d.box.y0 >= 0);
      CHECK(d.box.x1 <= 64);
      CHECK(d.box.y1 <= 64);
      CHECK(!d.box.empty());
      CHECK(d.mask.width() == d.box.width_px());
      CHECK(d.confidence >= 0.1f);
      CHECK(d.confidence <= 0.5f);
    }
  }
  CHECK(count / double(trials) == Approx(0.5).margin(0.04));
}

TEST_CASE("structural and unknown categories are never detected", "[perception]") {
  SimulatedDetectorConfig config = quiet_config();
  config.miss_rate = 0.0;
  config.area_half_px = 1.0;
  SimulatedDetector detector(config, kVocabulary);
  CHECK(detector.detectable() == std::vector<std::string>{"armchair", "chair", "sofa", "stool"});
  for (const char* category : {"wall", "floor", "bathtub"}) {
    const SyntheticView view(64, 40, 1.0f, category, 4, 4);
    for (int seed = 0; seed < 50; ++seed) CHECK(detector.detect(view.input(seed)).empty());
  }
}

TEST_CASE("simulated detector rejects inputs of mismatched size", "[perception]") {
  SimulatedDetector detector(quiet_config(), kVocabulary);
  SyntheticView view(32, 8, 2.0f, "chair");
  view.depth = DepthImage(16, 16);
  CHECK_THROWS_WITH(detector.detect(view.input(0)),
                    "simulated detector: depth is 16x16, instance is 32x32: must match");
  DetectorInput missing;
  CHECK_THROWS_WITH(detector.detect(missing),
                    "simulated detector: input needs depth, instance and instance_category");
}

}  // namespace stegnav::perception
