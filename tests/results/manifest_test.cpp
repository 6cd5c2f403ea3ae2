#include <catch2/catch.hpp>

#include <regex>

#include <nlohmann/json.hpp>

#include "results/result_fixtures.hpp"
#include "stegnav/core/error.hpp"
#include "stegnav/core/json_fields.hpp"
#include "stegnav/core/version.hpp"
#include "stegnav/results/manifest.hpp"
#include "support/temp_dir.hpp"

namespace stegnav::test {

TEST_CASE("manifest: written atomically and read back field by field", "[results]") {
  const TempDir dir;
  results::Manifest m = make_manifest("paper", {1, 4});
  m.resumes.push_back({"2026-01-02T03:04:05Z", "node7", {"stegnav", "eval", "--resume"}});
  m.merged_from.push_back({"shard1", {1, 4}, "node7", "2026-01-02T03:00:00Z"});
  results::write_manifest(dir.root(), m);
  CHECK_FALSE(std::filesystem::exists(dir.path("manifest.json.tmp")));
  const results::Manifest back = results::read_manifest(dir.root());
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
  CHECK(back.host == results::host_name());
  CHECK(std::regex_match(back.start_time, std::regex(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ)")));
  CHECK(back.command_line == m.command_line);
  CHECK(back.prompt_hashes == m.prompt_hashes);
  REQUIRE(back.resumes.size() == 1);
  CHECK(back.resumes[0].host == "node7");
  REQUIRE(back.merged_from.size() == 1);
  CHECK(back.merged_from[0].shard.index == 1);
}

TEST_CASE("manifest: an unknown or missing field is an error naming it", "[results]") {
  nlohmann::json j = results::to_json(make_manifest());
  j["colour"] = 1;
  CHECK_THROWS_WITH(results::manifest_from_json(j, "m.json"), Catch::Contains("m.json: colour: unknown field"));
  j = results::to_json(make_manifest());
  j.erase("protocol");
  CHECK_THROWS_WITH(results::manifest_from_json(j, "m.json"), Catch::Contains("m.json: protocol: missing"));
}

TEST_CASE("manifest: resume and merge compatibility name what differs", "[results]") {
  const results::Manifest a = make_manifest("paper", {0, 2});
  results::Manifest b = a;
  b.start_time = "2030-01-01T00:00:00Z";
  b.host = "elsewhere";
  CHECK_NOTHROW(results::check_compatible(a, b, results::Compatibility::resume, "old", "new"));
  b.config["agent"]["max_steps"] = 400;
  b.protocol = "goat-official";
  CHECK_THROWS_WITH(
      results::check_compatible(a, b, results::Compatibility::resume, "old/manifest.json", "--resume"),
      Catch::StartsWith("--resume: agent.max_steps is 400 here but ") &&
          Catch::Contains(" in old/manifest.json; 1 more differ: protocol"));
  results::Manifest other_shard = a;
  other_shard.shard.index = 1;
  CHECK_NOTHROW(results::check_compatible(a, other_shard, results::Compatibility::merge, "a", "b"));
  CHECK_THROWS_WITH(results::check_compatible(a, other_shard, results::Compatibility::resume, "a", "b"),
                    "b: shard.index is 1 here but 0 in a");
  other_shard.ablation = "sg";
  CHECK_THROWS_WITH(results::check_compatible(a, other_shard, results::Compatibility::merge, "a", "b"),
                    "b: ablation is \"sg\" here but \"full\" in a (shards of different runs cannot be merged)");
}

TEST_CASE("manifest: a data file whose bytes changed refuses the resume; one only moved does not", "[results]") {
  results::Manifest a = make_manifest();
  a.files["prompt grounding.txt"] = {"/src/configs/prompts/grounding.txt", std::string(64, 'a')};
  a.files["episodes content/x.json.gz"] = {"/eps/content/x.json.gz", std::string(64, 'b')};
  results::Manifest moved = a;
  moved.files["prompt grounding.txt"].path = "/elsewhere/configs/prompts/grounding.txt";
  CHECK_NOTHROW(results::check_compatible(a, moved, results::Compatibility::resume, "RUN/manifest.json", "--resume"));
  results::Manifest edited = a;
  edited.files["prompt grounding.txt"].sha256 = std::string(64, 'c');
  CHECK_THROWS_WITH(
      results::check_compatible(a, edited, results::Compatibility::resume, "RUN/manifest.json", "--resume"),
      "--resume: file prompt grounding.txt is sha256 cccccccccccc here but sha256 aaaaaaaaaaaa in RUN/manifest.json");
  results::Manifest fewer = a;
  fewer.files.erase("episodes content/x.json.gz");
  CHECK_THROWS_WITH(
      results::check_compatible(a, fewer, results::Compatibility::resume, "RUN/manifest.json", "--resume"),
      "--resume: file episodes content/x.json.gz is absent here but sha256 bbbbbbbbbbbb in RUN/manifest.json");
  // and the files survive the manifest's round trip
  CHECK(results::manifest_from_json(results::to_json(a), "m.json").files == a.files);
}

TEST_CASE("manifest: shard specs", "[results]") {
  CHECK(results::parse_shard("2/5").index == 2);
  CHECK(results::parse_shard("2/5").count == 5);
  CHECK(results::to_string(results::parse_shard("0/1")) == "0/1");
  for (const char* bad : {"5/5", "1", "-1/3", "a/b", "1/0", ""}) {
    CHECK_THROWS_WITH(results::parse_shard(bad), Catch::Contains("--shard = '" + std::string(bad) + "'"));
  }
}

}  // namespace stegnav::test
