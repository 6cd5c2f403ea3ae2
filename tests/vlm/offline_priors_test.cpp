#include <catch2/catch.hpp>

#include <fstream>

#include <nlohmann/json.hpp>

#include "offline_prompts.hpp"
#include "stegnav/vlm/offline_priors.hpp"
#include "support/temp_dir.hpp"

using namespace stegnav;
using namespace stegnav::vlm;
using nlohmann::json;

namespace {

ReasonerPriors read(const std::string& text) {
  return read_reasoner_priors(JsonFields(json::parse(text), "reasoner.json"));
}

const char* kMinimal = R"({"colours": [{"name": "red", "hue_min_deg": 330, "hue_max_deg": 20}]})";

}  // namespace

TEST_CASE("the shipped priors read and name colours like the dataset", "[vlm][offline][priors]") {
  const ReasonerPriors priors =
      read_reasoner_priors_file(stegnav::test::source_dir() + "/configs/priors/reasoner.json");
  CHECK(priors.sha256.size() == 64);
  CHECK(priors.look_alike("chair", "stool"));
  CHECK(priors.look_alike("stool", "chair"));
  CHECK_FALSE(priors.look_alike("chair", "chair"));
  CHECK_FALSE(priors.look_alike("chair", "toilet"));
  CHECK(priors.co_occurs("nightstand", "bed") == 0.9);  // read both ways
  CHECK(priors.co_occurs("chair", "toilet") == 0.0);
  CHECK(priors.colour_name(0, 0.9, 0.8) == "red");
  CHECK(priors.colour_name(220, 0.8, 0.8) == "blue");
  CHECK(priors.colour_name(120, 0.8, 0.7) == "green");
  CHECK(priors.colour_name(0, 0.0, 0.95) == "white");
  CHECK(priors.colour_name(0, 0.0, 0.5) == "grey");
  CHECK(priors.colour_name(30, 0.8, 0.1) == "black");
  CHECK(priors.colour_name(30, 0.7, 0.5) == "brown");
  CHECK(priors.colour_name(35, 0.3, 0.9) == "beige");
  CHECK(priors.colour_names().size() == 12);
}

TEST_CASE("the priors reader is strict and names the file and field", "[vlm][offline][priors]") {
  CHECK(read(kMinimal).colour_name(350, 1, 1) == "red");  // a wrapping hue range
  CHECK(read(kMinimal).colour_name(100, 1, 1).empty());
  CHECK_THROWS_WITH(read(R"({"colours": [{"name": "red"}], "lookalikes": []})"),
                    "reasoner.json: lookalikes: unknown field");
  CHECK_THROWS_WITH(read(R"({"colours": [{"name": "red", "hue_max": 3}]})"),
                    "reasoner.json: colours[0].hue_max: unknown field");
  CHECK_THROWS_WITH(read(R"({"colours": [{"hue_max_deg": 3}]})"), "reasoner.json: colours[0].name: missing");
  CHECK_THROWS_WITH(read(R"({"colours": [{"name": "red", "value_min": 2}]})"),
                    "reasoner.json: colours[0].value_min = 2.0: must be in [0, 1]");
  CHECK_THROWS_WITH(read(R"({"colours": []})"), "reasoner.json: colours: expected a non-empty array of colour rules");
  CHECK_THROWS_WITH(read(R"({"colours": [{"name": "red"}], "look_alikes": [["chair"]]})"),
                    "reasoner.json: look_alikes[0]: expected an array of at least two categories, got [\"chair\"]");
  CHECK_THROWS_WITH(read(R"({"colours": [{"name": "red"}], "co_occurrence": {"bed": {"lamp": 1.5}}})"),
                    "reasoner.json: co_occurrence.bed.lamp = 1.5: must be in [0, 1]");
  stegnav::test::TempDir dir;
  std::ofstream(dir.path("priors.json")) << R"({"colours": [{"name": "red"}], "colors": 1})";
  CHECK_THROWS_WITH(read_reasoner_priors_file(dir.path("priors.json")),
                    dir.path("priors.json") + ": colors: unknown field");
}

TEST_CASE("a missing priors file is an error naming it", "[vlm][offline][priors]") {
  OfflineReasonerConfig config = offline_test::test_config();
  config.priors_path = "/nonexistent/reasoner.json";
  CHECK_THROWS_WITH(OfflineReasoner(config), "/nonexistent/reasoner.json: cannot open file");
}
