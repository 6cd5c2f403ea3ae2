#include <catch2/catch.hpp>

#include <regex>

#include "eval/eval_fixtures.hpp"
#include "stegnav/core/error.hpp"
#include "stegnav/core/json_fields.hpp"
#include "stegnav/core/version.hpp"
#include "stegnav/eval/manifest.hpp"
#include "support/temp_dir.hpp"

namespace stegnav::test {

TEST_CASE("manifest: written atomically and read back field by field", "[eval]") {
  const TempDir dir;
  eval::Manifest m = make_manifest("paper", {1, 4});
  m.resumes.push_back({"2026-01-02T03:04:05Z", "node7", {"stegnav", "eval", "--resume"}});
  m.merged_from.push_back({"shard1", {1, 4}, "node7", "2026-01-02T03:00:00Z"});
  eval::write_manifest(dir.root(), m);
  CHECK_FALSE(std::filesystem::exists(dir.path("manifest.json.tmp")));
  const eval::Manifest back = eval::read_manifest(dir.root());
  CHECK(back.config == m.config);
  CHECK(back.seeds == m.seeds);
  CHECK(back.version == version_string());
  CHECK(back.git_revision == git_revision());
  CHECK(back.vlm_backend == "offline");
  CHECK(back.protocol == "paper");
  CHECK(back.profile == "paper");
  CHECK(back.agent == "stegnav");
  CHECK(back.ablation == "full");
  CHECK(back.episodes_dir == "episodes/goat_small");
  CHECK(back.shard.index == 1);
  CHECK(back.shard.count == 4);
  CHECK(back.host == eval::host_name());
  CHECK(std::regex_match(back.start_time, std::regex(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ)")));
  CHECK(back.command_line == m.command_line);
  CHECK(back.prompt_hashes == m.prompt_hashes);
  REQUIRE(back.resumes.size() == 1);
  CHECK(back.resumes[0].host == "node7");
  REQUIRE(back.merged_from.size() == 1);
  CHECK(back.merged_from[0].shard.index == 1);
}

TEST_CASE("manifest: an unknown or missing field is an error naming it", "[eval]") {
  nlohmann::json j = eval::to_json(make_manifest());
  j["colour"] = 1;
  CHECK_THROWS_WITH(eval::manifest_from_json(j, "m.json"), Catch::Contains("m.json: colour: unknown field"));
  j = eval::to_json(make_manifest());
  j.erase("protocol");
  CHECK_THROWS_WITH(eval::manifest_from_json(j, "m.json"), Catch::Contains("m.json: protocol: missing"));
}

TEST_CASE("manifest: resume and merge compatibility name what differs", "[eval]") {
  const eval::Manifest a = make_manifest("paper", {0, 2});
  eval::Manifest b = a;
  b.start_time = "2030-01-01T00:00:00Z";
  b.host = "elsewhere";
  CHECK_NOTHROW(eval::check_compatible(a, b, eval::Compatibility::resume, "old", "new"));
  b.config["agent"]["max_steps"] = 400;
  b.protocol = "goat-official";
  try {
    eval::check_compatible(a, b, eval::Compatibility::resume, "old/manifest.json", "this run");
    FAIL("expected an error");
  } catch (const Error& e) {
    const std::string message = e.what();
    CHECK_THAT(message, Catch::Contains("this run does not match old/manifest.json (cannot resume"));
    CHECK_THAT(message, Catch::Contains("config/agent/max_steps"));
    CHECK_THAT(message, Catch::Contains("protocol (\"paper\" vs \"goat-official\")"));
  }
  eval::Manifest other_shard = a;
  other_shard.shard.index = 1;
  CHECK_NOTHROW(eval::check_compatible(a, other_shard, eval::Compatibility::merge, "a", "b"));
  CHECK_THROWS_WITH(eval::check_compatible(a, other_shard, eval::Compatibility::resume, "a", "b"),
                    Catch::Contains("shard.index (0 vs 1)"));
  other_shard.ablation = "sg";
  CHECK_THROWS_WITH(eval::check_compatible(a, other_shard, eval::Compatibility::merge, "a", "b"),
                    Catch::Contains("ablation (\"full\" vs \"sg\")"));
}

TEST_CASE("manifest: shard specs", "[eval]") {
  CHECK(eval::parse_shard("2/5").index == 2);
  CHECK(eval::parse_shard("2/5").count == 5);
  CHECK(eval::to_string(eval::parse_shard("0/1")) == "0/1");
  for (const char* bad : {"5/5", "1", "-1/3", "a/b", "1/0", ""}) {
    CHECK_THROWS_WITH(eval::parse_shard(bad), Catch::Contains("--shard = '" + std::string(bad) + "'"));
  }
}

}  // namespace stegnav::test
