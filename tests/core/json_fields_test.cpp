#include <catch2/catch.hpp>

#include <cstdint>
#include <cstdio>
#include <fstream>

#include <nlohmann/json.hpp>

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

TEST_CASE("an integer field takes only integers that fit", "[core]") {
  // nlohmann's get<int>() would truncate 2.5, read true as 1 and convert 1e10
  // with undefined behaviour (found by fuzz_config)
  TopConfig config;
  CHECK_THROWS_WITH(config.load(nlohmann::json::parse(R"({"camera": {"width": 2.5}})"), "eval.json"),
                    "eval.json: camera.width: expected an integer, got 2.5");
  CHECK_THROWS_WITH(config.load(nlohmann::json::parse(R"({"camera": {"width": 1e10}})"), "eval.json"),
                    Catch::StartsWith("eval.json: camera.width: expected an integer, got 1"));
  CHECK_THROWS_WITH(config.load(nlohmann::json::parse(R"({"camera": {"width": true}})"), "eval.json"),
                    "eval.json: camera.width: expected an integer, got true");
  CHECK_THROWS_WITH(config.load(nlohmann::json::parse(R"({"camera": {"width": 4294967297}})"), "eval.json"),
                    Catch::StartsWith("eval.json: camera.width = 4294967297: out of range [-2147483648, 2147483647]"));
  std::uint64_t seed = 7;
  const nlohmann::json negative = nlohmann::json::parse(R"({"seed": -1})");
  JsonFields fields(negative, "run.json");
  CHECK_THROWS_WITH(fields.read("seed", &seed), Catch::StartsWith("run.json: seed = -1: out of range [0, "));
  CHECK(seed == 7);
  config.load(nlohmann::json::parse(R"({"camera": {"width": 640}})"), "eval.json");
  CHECK(config.camera.width == 640);
}

TEST_CASE("a number beyond a double in a JSON file is an error naming the file", "[core]") {
  const std::string path = "json_fields_test_overflow.json";
  {
    std::ofstream out(path);
    out << R"({"threads": 1e999})";
  }
  CHECK_THROWS_WITH(read_json_file(path), Catch::StartsWith(path + ": invalid JSON"));
  std::remove(path.c_str());
}
