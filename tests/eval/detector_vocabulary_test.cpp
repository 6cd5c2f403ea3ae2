// The detector's default vocabulary against what the scene generator
// places: every category of the built-in catalog (which backs every other
// catalog's missing categories) is a prompt of the default vocabulary, so a
// generated goal is never out of vocabulary by default.
#include <catch2/catch.hpp>

#include <algorithm>

#include "stegnav/perception/detector_config.hpp"
#include "stegnav/scene/catalog.hpp"

using namespace stegnav;

TEST_CASE("detector vocabulary: every category the generator places is a default prompt", "[eval]") {
  const std::vector<std::string> vocabulary = perception::default_vocabulary();
  const std::vector<std::string> placed = scene::make_primitive_catalog().categories();
  REQUIRE(placed.size() > 30);
  for (const std::string& category : placed) {
    INFO(category);
    CHECK(std::find(vocabulary.begin(), vocabulary.end(), category) != vocabulary.end());
  }
  // and it names more than the generator places, as a real prompt list does
  CHECK(vocabulary.size() > placed.size() + 20);
}
