#include "stegnav/perception/simulated_detector_config.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

namespace stegnav::perception {
namespace {

SimulatedDetectorConfig parse_detector_config(const char* text) {
  const nlohmann::json json = nlohmann::json::parse(text);
  return read_simulated_detector_config(JsonFields(json, "det.json"));
}

}  // namespace

TEST_CASE("simulated detector config reads fields over the defaults", "[perception]") {
  const SimulatedDetectorConfig config = parse_detector_config(R"({
    "miss_rate": 0.1, "erode_px": 4, "false_positives_per_view": 0.25,
    "confusions": {"chair": {"stool": 0.3}}
  })");
  CHECK(config.miss_rate == 0.1);
  CHECK(config.erode_px == 4);
  CHECK(config.false_positives_per_view == 0.25);
  CHECK(config.area_half_px == SimulatedDetectorConfig{}.area_half_px);
  REQUIRE(config.confusions.size() == 1);
  CHECK(config.confusions.at("chair").at("stool") == 0.3);

  const SimulatedDetectorConfig defaults = parse_detector_config("{}");
  CHECK(defaults.confusions.at("table").at("desk") == 0.1);
  CHECK(defaults.structural_categories == std::vector<std::string>{"wall", "floor", "ceiling"});
}

TEST_CASE("simulated detector config errors name the field", "[perception]") {
  CHECK_THROWS_WITH(parse_detector_config(R"({"miss_rat": 0.1})"), "det.json: miss_rat: unknown field");
  CHECK_THROWS_WITH(parse_detector_config(R"({"miss_rate": 2})"), "det.json: miss_rate = 2: must be in [0, 1]");
  CHECK_THROWS_WITH(parse_detector_config(R"({"erode_px": "two"})"), "det.json: erode_px: expected an integer, got \"two\"");
  CHECK_THROWS_WITH(parse_detector_config(R"({"false_positive_min_size": 0.5, "false_positive_max_size": 0.2})"),
                    "det.json: false_positive_max_size = 0.2: must be in [false_positive_min_size, 1]");
  CHECK_THROWS_WITH(parse_detector_config(R"({"confusions": {"chair": {"stool": 1.5}}})"),
                    "det.json: confusions.chair.stool = 1.5: must be in [0, 1]");
  CHECK_THROWS_WITH(parse_detector_config(R"({"confusions": {"chair": {"stool": 0.6, "armchair": 0.6}}})"),
                    "det.json: confusions.chair: probabilities sum to 1.2: must be <= 1");
  CHECK_THROWS_WITH(parse_detector_config(R"({"confusions": {"chair": 0.5}})"),
                    "det.json: confusions.chair: expected an object, got 0.5");
}

}  // namespace stegnav::perception
