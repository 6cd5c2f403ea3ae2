#include <catch2/catch.hpp>

#include <fstream>

#include "stegnav/agent/prompt_template.hpp"
#include "stegnav/core/error.hpp"
#include "stegnav/core/sha256.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

namespace stegnav::agent {
namespace {

std::string write(const test::TempDir& dir, const std::string& name, const std::string& text) {
  const std::string path = dir.path(name);
  std::ofstream(path) << text;
  return path;
}

RgbImage solid(int r) { return RgbImage(4, 4, static_cast<std::uint8_t>(r)); }

}  // namespace

TEST_CASE("prompt template: markers, images in place, comments dropped", "[agent]") {
  test::TempDir dir;
  const std::string text =
      "# a comment\n[system]\nYou find <B> things.\n[user]\nQuestion: <QUESTION>\n<REFERENCE_IMAGE>\n"
      "Format <ID> stays.\n<ITEMS>\nEnd.\n";
  const PromptTemplate t = PromptTemplate::load(write(dir, "t.txt", text), vlm::PromptKind::navigation);
  CHECK(t.hash() == sha256_hex(text));
  PromptFields fields;
  fields.text["B"] = "50";
  fields.text["QUESTION"] = "Can you find the chair?";
  fields.images["REFERENCE_IMAGE"] = solid(10);
  fields.lists["ITEMS"] = {PromptListItem{"Image 1: a", solid(20)}, PromptListItem{"Image 2: b", RgbImage()}};
  const vlm::VlmRequest r = t.fill(fields);
  REQUIRE(r.messages.size() == 2);
  CHECK(r.messages[0].role == vlm::Role::system);
  CHECK(r.messages[0].parts.at(0).text == "You find 50 things.");
  const auto& parts = r.messages[1].parts;
  REQUIRE(parts.size() == 5);
  CHECK(parts[0].text == "Question: Can you find the chair?");
  CHECK(parts[1].type == vlm::ContentPart::Type::image);
  CHECK(parts[1].image.at(0, 0) == 10);
  CHECK(parts[2].text == "Format <ID> stays.\nImage 1: a");
  CHECK(parts[3].image.at(0, 0) == 20);
  CHECK(parts[4].text == "Image 2: b\nEnd.");
  CHECK(r.kind == vlm::PromptKind::navigation);
}

TEST_CASE("prompt template: an absent image is dropped, an unfilled text marker is an error", "[agent]") {
  test::TempDir dir;
  const PromptTemplate t = PromptTemplate::load(write(dir, "t.txt", "[user]\nQ: <QUESTION>\n<REFERENCE_IMAGE>\n<MISSING>\n"),
                                                vlm::PromptKind::navigation);
  PromptFields fields;
  fields.text["QUESTION"] = "x";
  fields.text["MISSING"] = "y";
  const vlm::VlmRequest r = t.fill(fields);
  REQUIRE(r.messages.size() == 1);
  REQUIRE(r.messages[0].parts.size() == 1);
  CHECK(r.messages[0].parts[0].text == "Q: x\ny");
  fields.text.erase("MISSING");
  CHECK_THROWS_WITH(t.fill(fields), Catch::Contains("<MISSING> was not filled"));
}

TEST_CASE("prompt template: bad files name the file", "[agent]") {
  test::TempDir dir;
  CHECK_THROWS_WITH(PromptTemplate::load(dir.path("none.txt"), vlm::PromptKind::navigation),
                    Catch::Contains("none.txt: cannot open"));
  CHECK_THROWS_WITH(PromptTemplate::load(write(dir, "a.txt", "text first\n[user]\nx\n"), vlm::PromptKind::navigation),
                    Catch::Contains("a.txt:1: text before"));
  CHECK_THROWS_WITH(PromptTemplate::load(write(dir, "b.txt", "[system]\nx\n"), vlm::PromptKind::navigation),
                    Catch::Contains("b.txt: no [user] section"));
}

TEST_CASE("prompt template: the five paper prompts load and fill", "[agent]") {
  const PromptSet set = PromptSet::load(test::source_dir() + "/configs/prompts");
  CHECK(set.hashes().size() == 5);
  PromptFields fields;
  fields.text = {{"QUESTION", "Can you find the bed?"}, {"SCENE_GRAPH", "1: bed, bedroom, []"}, {"MAX_SELECTED", "20"},
                 {"CLASS", "bed"},  {"QUERY_LINE", "Language query: the blue bed"}, {"B", "50"},
                 {"SERIALIZED_EVENT_GRAPH", "Query Event: target bed, modality object"},
                 {"OLD_QUERY", "a"}, {"NEW_QUERY", "b"}};
  fields.lists["CANDIDATES"] = {PromptListItem{"Instance 1: bed, room bedroom, position (0.00, 0.00, 0.50), near nothing",
                                               RgbImage(8, 8, 100)}};
  fields.lists["ORDERED_IMAGE_LIST"] = {};
  fields.lists["TERMINAL_OBSERVATIONS"] = {};
  for (const PromptTemplate* t : {&set.prefilter, &set.grounding, &set.navigation, &set.verification, &set.identity}) {
    const vlm::VlmRequest r = t->fill(fields);
    CHECK(r.messages.back().role == vlm::Role::user);
    vlm::validate_request(r);
  }
  // the navigation prompt carries the paper's output format line
  const vlm::VlmRequest nav = set.navigation.fill(fields);
  std::string all;
  for (const auto& part : nav.messages.back().parts) all += part.text;
  CHECK(all.find("Output exactly one of Object <ID>, Frontier <ID>, or Image <ID>, ") != std::string::npos);
  CHECK(nav.messages[0].parts[0].text.find("within 50 high-level steps") != std::string::npos);
}

}  // namespace stegnav::agent
