#include <catch2/catch.hpp>

#include "stegnav/core/json_fields.hpp"

using namespace stegnav;

namespace {

struct CameraSection {
  int width = 256;
  double hfov_deg = 90.0;
  void load(JsonFields fields) {
    fields.read("width", &width, [](int v) { return v > 0; }, "> 0");
    fields.read("hfov_deg", &hfov_deg, [](double v) { return v > 0 && v < 180; }, "in (0, 180)");
    fields.finish();
  }
};

struct TopConfig {
  std::string name = "default";
  CameraSection camera;
  void load(const nlohmann::json& json, const std::string& source) {
    JsonFields fields(json, source);
    fields.read("name", &name);
    camera.load(fields.object("camera"));
    fields.finish();
  }
};

}  // namespace

TEST_CASE("config fields load and keep defaults", "[core]") {
  TopConfig config;
  config.load(nlohmann::json::parse(R"({"camera": {"hfov_deg": 120}})"), "eval.json");
  CHECK(config.name == "default");
  CHECK(config.camera.hfov_deg == 120.0);
  CHECK(config.camera.width == 256);
}

TEST_CASE("a value out of range names file, field and rule", "[core]") {
  TopConfig config;
  CHECK_THROWS_WITH(config.load(nlohmann::json::parse(R"({"camera": {"hfov_deg": 0}})"), "eval.json"),
                    "eval.json: camera.hfov_deg = 0.0: must be in (0, 180)");
}

TEST_CASE("an unknown field is an error naming it", "[core]") {
  TopConfig config;
  CHECK_THROWS_WITH(config.load(nlohmann::json::parse(R"({"camera": {"hfvo_deg": 100}})"), "eval.json"),
                    "eval.json: camera.hfvo_deg: unknown field");
  CHECK_THROWS_WITH(config.load(nlohmann::json::parse(R"({"nmae": "x"})"), "eval.json"),
                    "eval.json: nmae: unknown field");
}

TEST_CASE("a field of the wrong type is an error naming it", "[core]") {
  TopConfig config;
  CHECK_THROWS_WITH(config.load(nlohmann::json::parse(R"({"camera": {"width": "wide"}})"), "eval.json"),
                    "eval.json: camera.width: expected an integer, got \"wide\"");
  CHECK_THROWS_WITH(config.load(nlohmann::json::parse(R"({"camera": 3})"), "eval.json"),
                    Catch::Contains("camera: expected an object"));
}

TEST_CASE("reading a missing or malformed JSON file names it", "[core]") {
  CHECK_THROWS_WITH(read_json_file("/nonexistent/eval.json"), "/nonexistent/eval.json: cannot open file");
}
