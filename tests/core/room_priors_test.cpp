#include "stegnav/core/room_priors.hpp"

#include <catch2/catch.hpp>
#include <fstream>

#include <nlohmann/json.hpp>

#include "support/temp_dir.hpp"

namespace stegnav {
namespace {

const std::string kProjectPriors = std::string(STEGNAV_SOURCE_DIR) + "/configs/priors/room_categories.json";

std::string write_file(const test::TempDir& dir, const std::string& text) {
  const std::string path = dir.path("priors.json");
  std::ofstream(path) << text;
  return path;
}

}  // namespace

TEST_CASE("the project's room priors cover the generator's room types", "[core]") {
  const RoomPriors priors = read_room_priors_file(kProjectPriors);
  for (const char* type : {"living room", "kitchen", "bedroom", "bathroom", "dining room", "office",
                           "hallway", "laundry room"}) {
    CHECK(priors.weights.count(type) == 1);
  }
  CHECK(priors.weight("bedroom", "bed") == Approx(1.0));
  CHECK(priors.weight("bedroom", "toilet") == 0.0);
  CHECK(priors.weight("garage", "bed") == 0.0);
}

TEST_CASE("room type inference picks the type the categories point to", "[core]") {
  const RoomPriors priors = read_room_priors_file(kProjectPriors);
  CHECK(priors.best_room_type({"bed", "nightstand"}) == std::optional<std::string>("bedroom"));
  CHECK(priors.best_room_type({"toilet", "sink", "mirror"}) == std::optional<std::string>("bathroom"));
  CHECK(priors.best_room_type({"refrigerator", "chair", "chair"}) == std::optional<std::string>("kitchen"));
  CHECK(priors.best_room_type({"sofa", "tv", "plant"}) == std::optional<std::string>("living room"));
  CHECK(priors.best_room_type({"table", "chair", "chair", "chair", "chair", "sideboard"}) ==
        std::optional<std::string>("dining room"));
  // too little evidence: no type
  CHECK_FALSE(priors.best_room_type({}).has_value());
  CHECK_FALSE(priors.best_room_type({"plant"}).has_value());
  CHECK(priors.score("bedroom", {"bed", "bed"}) == Approx(2.0));
}

TEST_CASE("the room priors reader rejects unknown fields and bad weights naming the file", "[core]") {
  test::TempDir dir("stegnav-priors");
  const std::string unknown = write_file(dir, R"({"min_score": 1, "room_typs": {}})");
  CHECK_THROWS_WITH(read_room_priors_file(unknown), Catch::Contains(unknown) && Catch::Contains("room_types: missing"));
  const std::string extra =
      write_file(dir, R"({"min_score": 1, "room_types": {"bedroom": {"bed": 1}}, "minscore": 2})");
  CHECK_THROWS_WITH(read_room_priors_file(extra), Catch::Contains(extra + ": minscore: unknown field"));
  const std::string weight = write_file(dir, R"({"room_types": {"bedroom": {"bed": 1.5}}})");
  CHECK_THROWS_WITH(read_room_priors_file(weight),
                    Catch::Contains(weight + ": room_types.bedroom.bed = 1.5: must be in [0, 1]"));
  const std::string text = write_file(dir, R"({"room_types": {"bedroom": {"bed": "big"}}})");
  CHECK_THROWS_WITH(read_room_priors_file(text), Catch::Contains("room_types.bedroom.bed: expected a number"));
  const std::string empty = write_file(dir, R"({"room_types": {"bedroom": {}}})");
  CHECK_THROWS_WITH(read_room_priors_file(empty), Catch::Contains("room_types.bedroom: no categories"));
}

}  // namespace stegnav
