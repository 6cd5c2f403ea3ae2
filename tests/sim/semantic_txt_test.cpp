#include "stegnav/sim/semantic_txt.hpp"

#include <catch2/catch.hpp>

#include <fstream>

#include "stegnav/core/error.hpp"
#include "support/temp_dir.hpp"

namespace stegnav::sim {
namespace {

const std::string kSource = "scene.semantic.txt";

// The message of the stegnav::Error that parsing `text` throws ("" if none).
std::string parse_error(const std::string& text) {
  try {
    parse_semantic_txt(text, kSource);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

std::string with_header(const std::string& lines) { return "HM3D Semantic Annotations\n" + lines; }

void require_same(const SemanticAnnotations& a, const SemanticAnnotations& b) {
  REQUIRE(a.objects().size() == b.objects().size());
  for (size_t i = 0; i < a.objects().size(); ++i) {
    CHECK(a.objects()[i].id == b.objects()[i].id);
    CHECK(a.objects()[i].color_rgb == b.objects()[i].color_rgb);
    CHECK(a.objects()[i].category == b.objects()[i].category);
    CHECK(a.objects()[i].region_id == b.objects()[i].region_id);
  }
}

SemanticAnnotations sample() {
  return SemanticAnnotations({{1, 0x8D6C6F, "wall", 1},
                              {2, 0x0000FF, "kitchen cabinet", -1},
                              {7, 0xABCDEF, "table, dining", 12},
                              {12, 0x000001, "the \"best\" chair", 0}});
}

}  // namespace

TEST_CASE("semantic.txt: parses HM3D lines and looks ids and colours up", "[sim]") {
  const SemanticAnnotations annotations = parse_semantic_txt(
      with_header("1,8D6C6F,\"wall\",1\r\n2,ff00aa,\"chair\",-1\n\n\n"), kSource);
  REQUIRE(annotations.objects().size() == 2);
  const SemanticObject* wall = annotations.find(1);
  REQUIRE(wall != nullptr);
  CHECK(wall->color_rgb == 0x8D6C6F);
  CHECK(wall->category == "wall");
  CHECK(wall->region_id == 1);
  CHECK(annotations.find(2)->color_rgb == 0xFF00AA);
  CHECK(annotations.find(2)->region_id == -1);
  CHECK(annotations.find(3) == nullptr);
  CHECK(annotations.id_for_color(0xFF00AA) == 2);
  CHECK(annotations.id_for_color(0x123456) == 0);
}

TEST_CASE("semantic.txt: a header alone is an empty annotation set", "[sim]") {
  CHECK(parse_semantic_txt("HM3D Semantic Annotations", kSource).empty());
  CHECK(parse_semantic_txt("HM3D Semantic Annotations\n", kSource).empty());
}

TEST_CASE("semantic.txt: commas and doubled quotes inside the category", "[sim]") {
  const SemanticAnnotations annotations =
      parse_semantic_txt(with_header("3,00FF00,\"table, dining, round\",2\n"
                                     "4,00FF01,\"a \"\"quoted\"\" one\",2\n"),
                         kSource);
  CHECK(annotations.find(3)->category == "table, dining, round");
  CHECK(annotations.find(4)->category == "a \"quoted\" one");
}

TEST_CASE("semantic.txt: format and parse round trip", "[sim]") {
  const std::string text = format_semantic_txt(sample());
  CHECK(text.rfind("HM3D Semantic Annotations\n", 0) == 0);
  CHECK(text.find("1,8D6C6F,\"wall\",1\n") != std::string::npos);
  CHECK(text.find("7,ABCDEF,\"table, dining\",12\n") != std::string::npos);
  CHECK(text.find("12,000001,") != std::string::npos);  // zero-padded, uppercase
  require_same(parse_semantic_txt(text, kSource), sample());
  CHECK(format_semantic_txt(parse_semantic_txt(text, kSource)) == text);
}

TEST_CASE("semantic.txt: write and read a file round trip", "[sim]") {
  const test::TempDir dir;
  const std::string path = dir.path("x.semantic.txt");
  write_semantic_txt(path, sample());
  require_same(read_semantic_txt(path), sample());
}

TEST_CASE("semantic.txt: each malformed line names the file and line", "[sim]") {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"x,8D6C6F,\"wall\",1", "id 'x' is not a positive integer"},
      {"-1,8D6C6F,\"wall\",1", "id '-1' is not a positive integer"},
      {",8D6C6F,\"wall\",1", "id '' is not a positive integer"},
      {"99999999999,8D6C6F,\"wall\",1", "id 99999999999 is too large"},
      {"4294967296,8D6C6F,\"wall\",1", "id 4294967296 is too large"},
      {"0,8D6C6F,\"wall\",1", "id 0 is reserved for 'no instance'"},
      {"5,8D6C6,\"wall\",1", "colour '8D6C6' is not 6 hex digits (RRGGBB)"},
      {"5,8D6C6G,\"wall\",1", "colour '8D6C6G' is not 6 hex digits"},
      {"5,#8D6C6F,\"wall\",1", "colour '#8D6C6F' is not 6 hex digits"},
      {"5,8D6C6F,\"wall,1", "unterminated quote in category"},
      {"5,8D6C6F,wall,1", "category must start with '\"'"},
      {"5,8D6C6F,\"wall\"", "missing field 'region_id'"},
      {"5,8D6C6F,\"wall\"1", "missing field 'region_id'"},
      {"5,8D6C6F", "missing field 'category'"},
      {"5", "missing field 'color'"},
      {"5,8D6C6F,\"wall\",", "region id '' is not an integer"},
      {"5,8D6C6F,\"wall\",one", "region id 'one' is not an integer"},
      {"5,8D6C6F,\"wall\",1234567890", "region id 1234567890 is out of range"},
      {"5,8D6C6F,\"wall\",1,2", "unexpected text after region_id"},
  };
  for (const auto& [line, what] : cases) {
    INFO("line: " << line);
    const std::string message = parse_error(with_header("1,000001,\"ok\",0\n" + line + "\n"));
    CHECK(message.rfind(kSource + ":3: ", 0) == 0);
    CHECK_THAT(message, Catch::Matchers::Contains(what));
  }
}

TEST_CASE("semantic.txt: exact messages for id 0 and duplicates", "[sim]") {
  CHECK(parse_error(with_header("0,8D6C6F,\"wall\",1\n")) ==
        "scene.semantic.txt:2: id 0 is reserved for 'no instance'");
  CHECK(parse_error(with_header("1,8D6C6F,\"wall\",1\n2,000002,\"a\",1\n1,000003,\"b\",1\n")) ==
        "scene.semantic.txt:4: duplicate id 1 (first on line 2)");
  CHECK(parse_error(with_header("1,8D6C6F,\"wall\",1\n2,8d6c6f,\"door\",1\n")) ==
        "scene.semantic.txt:3: duplicate colour 8D6C6F (first on line 2)");
}

TEST_CASE("semantic.txt: missing header, inner empty line, missing file", "[sim]") {
  CHECK(parse_error("1,8D6C6F,\"wall\",1\n") ==
        "scene.semantic.txt:1: missing header line \"HM3D Semantic Annotations\"");
  CHECK(parse_error("") == "scene.semantic.txt:1: missing header line \"HM3D Semantic Annotations\"");
  CHECK(parse_error(with_header("1,8D6C6F,\"wall\",1\n\n2,000002,\"a\",1\n")) ==
        "scene.semantic.txt:3: empty line before the last object");

  const test::TempDir dir;
  const std::string path = dir.path("absent.semantic.txt");
  CHECK_THROWS_WITH(read_semantic_txt(path), path + ": cannot open file");
  CHECK_THROWS_WITH(write_semantic_txt(dir.path("no/such/dir.txt"), sample()),
                    dir.path("no/such/dir.txt") + ": cannot write file");
}

TEST_CASE("semantic annotations: the constructor rejects what the file format forbids", "[sim]") {
  CHECK_THROWS_AS(SemanticAnnotations({{0, 0x000001, "a", 0}}), Error);
  CHECK_THROWS_WITH(SemanticAnnotations({{1, 0x000001, "a", 0}, {1, 0x000002, "b", 0}}),
                    "semantic annotations: duplicate id 1");
  CHECK_THROWS_WITH(SemanticAnnotations({{1, 0x000001, "a", 0}, {2, 0x000001, "b", 0}}),
                    "semantic annotations: colour 000001 of id 2 is already used by id 1");
  CHECK_THROWS_AS(SemanticAnnotations({{1, 0x1000000, "a", 0}}), Error);
  CHECK_THROWS_AS(format_semantic_txt(SemanticAnnotations({{1, 0x000001, "two\nlines", 0}})), Error);
}

}  // namespace stegnav::sim
