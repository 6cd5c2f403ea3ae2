#include <catch2/catch.hpp>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "stegnav/core/error.hpp"
#include "stegnav/core/json_fields.hpp"
#include "stegnav/results/sweep_layout.hpp"
#include "support/temp_dir.hpp"

namespace stegnav::test {

TEST_CASE("sweep layout: the five cumulative configs in the paper's order", "[results]") {
  const std::vector<results::SweepConfig>& configs = results::sweep_configs();
  REQUIRE(configs.size() == 5);
  const char* names[] = {"none", "sg", "sg+qig", "sg+qig+ofg", "full"};
  for (size_t i = 0; i < 5; ++i) {
    CHECK(configs[i].name == names[i]);
    CHECK(results::to_string(configs[i].components) == names[i]);
    CHECK(results::parse_components(names[i]) == configs[i].components);
  }
  CHECK_FALSE(configs[0].components.sg);
  CHECK(configs[1].components == results::Components{true, false, false, false});
  CHECK(configs[4].components == results::Components{true, true, true, true});
}

TEST_CASE("sweep layout: component names parse and print", "[results]") {
  CHECK(results::parse_components("sg+qig+ofg+dwm") == results::Components{true, true, true, true});
  CHECK(results::to_string(results::parse_components("dwm+sg")) == "sg+dwm");
  CHECK_THROWS_WITH(results::parse_components("sg+foo"), Catch::Contains("unknown component 'foo'"));
  CHECK_THROWS_WITH(results::parse_components("sg+sg"), Catch::Contains("'sg' given twice"));
  CHECK_THROWS_WITH(results::parse_components(""), Catch::Contains("unknown component ''"));
}

TEST_CASE("sweep layout: sweep.json lists each config's folder and summary", "[results]") {
  const TempDir dir;
  std::filesystem::create_directories(dir.path("sg"));
  write_json_file(dir.path("sg/summary.json"), {{"success_rate", 0.5}});
  std::filesystem::create_directories(dir.path("full"));
  write_json_file(dir.path("full/summary.json"), {{"success_rate", 0.7}});
  results::write_sweep_json(dir.root(), {{"split", "goat_small"}});
  const results::SweepFile sweep = results::read_sweep_json(dir.root());
  CHECK(sweep.settings.at("split") == "goat_small");
  REQUIRE(sweep.entries.size() == 5);
  CHECK(sweep.entries[0].summary.is_null());
  CHECK(sweep.entries[1].folder == "sg");
  CHECK(sweep.entries[1].summary.at("success_rate") == 0.5);
  CHECK(sweep.entries[4].summary.at("success_rate") == 0.7);
  CHECK(sweep.entries[4].config.components == results::Components{true, true, true, true});
  CHECK(read_json_file(dir.path("sweep.json")).at("configs")[2].at("components").at("qig") == true);
}

}  // namespace stegnav::test
