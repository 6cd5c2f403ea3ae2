#include "stegnav/scene/category_rules.hpp"

#include <catch2/catch.hpp>

#include <array>
#include <fstream>

#include <nlohmann/json.hpp>

#include "stegnav/core/error.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"
#include "support/eval_runs.hpp"

namespace stegnav::scene {
namespace {

using test::write_text;

std::string rules_path() { return test::source_dir() + "/configs/catalog_categories.json"; }

TEST_CASE("category rules: whole-word and prefix keyword matching", "[catalog]") {
  CHECK(contains_words("bunk bed", "bed"));
  CHECK(contains_words("bed 140x190", "bed"));
  CHECK_FALSE(contains_words("bedside table", "bed"));
  CHECK_FALSE(contains_words("armchair", "chair"));
  CHECK(contains_words("captain's bed", "bed"));
  CHECK(contains_words("chair with cushion", "chair with"));
  CHECK_FALSE(contains_words("chair without cushion", "chair with"));
  CHECK(contains_words("orchids", "orchid*"));
  CHECK_FALSE(contains_words("my orchids", "chid*"));
  CHECK(ascii_lower("TV 16:9 \xC3\x89") == "tv 16:9 \xC3\x89");
}

TEST_CASE("category rules: first match wins, vetoes and catalog categories", "[catalog]") {
  const CategoryRules rules({
      {"", {}, {}, {"exterior"}},
      {"nightstand", {"bedside table"}, {}, {}},
      {"bed", {"bed"}, {"couch"}, {}},
      {"sofa", {"couch", "sofa"}, {}, {}},
      {"kitchen_counter", {"island"}, {}, {"kitchen"}},
  });
  CHECK(rules.category_of("Bedside table", "Bedroom") == "nightstand");
  CHECK(rules.category_of("Bunk bed", "Bedroom") == "bed");
  CHECK(rules.category_of("Bed couch", "Living room") == "sofa");  // vetoed for bed
  CHECK(rules.category_of("Bed", "Exterior") == "");               // the first rule unmaps it
  CHECK(rules.matching_rule("Bed", "Exterior") == 0);
  CHECK(rules.category_of("Island", "Kitchen") == "kitchen_counter");
  CHECK(rules.category_of("Island", "Living room") == "");
  CHECK(rules.matching_rule("Teapot", "Kitchen") == -1);
}

TEST_CASE("category rules: invalid rules and files are errors naming the field", "[catalog]") {
  CHECK_THROWS_WITH(CategoryRules({{"chair", {}, {"x"}, {}}}, "r.json"),
                    Catch::Contains("r.json: rules[0]: needs name_any or catalog_category_any"));
  CHECK_THROWS_WITH(CategoryRules({{"chair", {"Chair"}, {}, {}}}, "r.json"),
                    Catch::Contains("r.json: rules[0].name_any: keyword 'Chair' must be lower case"));
  test::TempDir dir;
  const std::string path = dir.path("rules.json");
  write_text(path, R"({"rules": [{"category": "bed", "name_any": ["bed"], "nmae_none": ["x"]}]})");
  CHECK_THROWS_WITH(CategoryRules::read_file(path),
                    Catch::Contains("rules.json: rules[0].nmae_none: unknown field"));
  write_text(path, R"({"rules": [{"category": "bed", "name_any": "bed"}]})");
  CHECK_THROWS_WITH(CategoryRules::read_file(path),
                    Catch::Contains("rules.json: rules[0].name_any: expected an array of strings"));
  write_text(path, R"({"rules": [{"name_any": ["bed"]}]})");
  CHECK_THROWS_WITH(CategoryRules::read_file(path),
                    Catch::Contains("rules.json: rules[0].category: missing"));
  write_text(path, R"({"rulez": []})");
  CHECK_THROWS_WITH(CategoryRules::read_file(path), Catch::Contains("rules.json: rulez: unknown field"));
}

TEST_CASE("category rules: the project's mapping file", "[catalog]") {
  const CategoryRules rules = CategoryRules::read_file(rules_path());
  CHECK(rules.rules().size() > 40);
  // (item name, Sweet Home 3D category) -> benchmark category, from the real catalogs
  const std::vector<std::array<const char*, 3>> cases = {
      {"Bed 140x190", "Bedroom", "bed"},         {"Bedside table", "Bedroom", "nightstand"},
      {"Bunk bed", "Bedroom", "bed"},            {"Opened convertible sofa BZ", "Bedroom", "bed"},
      {"Convertible sofa BZ", "Bedroom", "sofa"}, {"Futon couch", "Living room", "sofa"},
      {"Chair", "Living room", "chair"},         {"Armchair", "Office", "armchair"},
      {"Bar stool", "Living room", "stool"},     {"Toilets unit", "Bathroom", "toilet"},
      {"Toilet brush", "Bathroom", ""},          {"Flat TV", "Living room", "tv"},
      {"TV unit", "Living room", "cabinet"},     {"TV remote control", "Living room", "remote control"},
      {"Apple iMac 1998", "Office", "tv"}, {"Ficus", "Living room", "plant"},
      {"Orchids", "Living room", "plant"},       {"Desk lamp", "Lights", "lamp"},
      {"Desk", "Office", "desk"},                {"Coffee table", "Living room", "coffee table"},
      {"Round table", "Living room", "table"},   {"Table tennis", "Miscellaneous", ""},
      {"Table", "Exterior", ""},                 {"Fridge & Freezer", "Kitchen", "refrigerator"},
      {"Double oven", "Kitchen", "oven"},        {"Induction cooker 4 zones", "Kitchen", "stove"},
      {"Clothes washing machine", "Kitchen", "washing machine"}, {"Island", "Kitchen", "island"},
      {"Washbasin with cabinet", "Bathroom", "sink"}, {"Corner bathtub", "Bathroom", "bathtub"},
      {"Fitted bath", "Bathroom", "bathtub"},    {"Bathmat", "Bathroom", "rug"},
      {"Shower stall", "Bathroom", "shower"},    {"Shower curtain", "Bathroom", ""},
      {"Grand piano", "Living room", "piano"},   {"Piano bench", "Living room", "bench"},
      {"Cuckoo clock", "Miscellaneous", "clock"}, {"Frame", "Miscellaneous", "picture"},
      {"Door", "Doors and windows", ""},         {"Blue light source", "Lights", ""},
      {"Chest", "Bedroom", "dresser"},           {"Chest freezer", "Kitchen", ""},
  };
  for (const auto& [name, group, expected] : cases) {
    INFO(name << " (" << group << ")");
    CHECK(rules.category_of(name, group) == expected);
  }
}

}  // namespace
}  // namespace stegnav::scene
