#include <catch2/catch.hpp>

#include "stegnav/vlm/output_parsers.hpp"

using namespace stegnav::vlm;
using Target = NavigationChoice::Target;

namespace {

const NavigationIds kParserIds{{3, 12, 40}, {1, 7}, {0, 2}};

}  // namespace

TEST_CASE("navigation replies name an object, a frontier or an earlier image", "[vlm][parse]") {
  NavigationChoice choice = parse_navigation_choice(
      "Object 12\nThe red armchair in the living room matches the reference image; path cost 3.1 m.", kParserIds);
  CHECK(choice.target == Target::object);
  CHECK(choice.id == 12);
  choice = parse_navigation_choice("  frontier   7  \r\n\r\nUnexplored hallway to the north.", kParserIds);
  CHECK(choice.target == Target::frontier);
  CHECK(choice.id == 7);
  choice = parse_navigation_choice("IMAGE 2, Coffee Table.\nVisible at the left edge of image 2.", kParserIds);
  CHECK(choice.target == Target::image);
  CHECK(choice.id == 2);
  CHECK(choice.category == "Coffee Table");
  choice = parse_navigation_choice("\n\n**Object 3**\n", kParserIds);
  CHECK(choice.id == 3);
  choice = parse_navigation_choice("`Frontier 1`.", kParserIds);
  CHECK(choice.target == Target::frontier);
}

TEST_CASE("navigation replies with ids not in the prompt or garbage are rejected", "[vlm][parse]") {
  CHECK_THROWS_WITH(parse_navigation_choice("Object 13", kParserIds),
                    "navigation reply: object 13 was not in the prompt (object ids: 3, 12, 40)");
  CHECK_THROWS_WITH(parse_navigation_choice("Frontier 3", kParserIds),
                    "navigation reply: frontier 3 was not in the prompt (frontier ids: 1, 7)");
  CHECK_THROWS_AS(parse_navigation_choice("Image 5, chair", kParserIds), ParseError);
  CHECK_THROWS_WITH(parse_navigation_choice("Image 2", kParserIds), Catch::Contains("has no \", <CLASS>\""));
  CHECK_THROWS_AS(parse_navigation_choice("Image 2, ", kParserIds), ParseError);
  CHECK_THROWS_WITH(parse_navigation_choice("I think we should go to Object 12.", kParserIds),
                    Catch::Contains("is not \"Object <ID>\", \"Frontier <ID>\" or \"Image <ID>, <CLASS>\""));
  CHECK_THROWS_AS(parse_navigation_choice("Object twelve", kParserIds), ParseError);
  CHECK_THROWS_AS(parse_navigation_choice("Object 12 or Frontier 7", kParserIds), ParseError);
  CHECK_THROWS_AS(parse_navigation_choice("Object -3", kParserIds), ParseError);
  CHECK_THROWS_AS(parse_navigation_choice("Object 1e3", kParserIds), ParseError);
  CHECK_THROWS_WITH(parse_navigation_choice("   \n\t\n", kParserIds), "navigation reply: empty");
  CHECK_THROWS_AS(parse_navigation_choice("{\"choice\": \"Object 12\"}", kParserIds), ParseError);
}

TEST_CASE("grounding replies score every candidate once", "[vlm][parse]") {
  const auto scores = parse_grounding_scores(
      "4 0.92 Red fabric armchair beside the window, matches the reference image.\n"
      "Instance 9: 0.15, grey office chair in the study\n"
      "- 11 0 no visual evidence of a cushion\n"
      "\n"
      "All other candidates were judged on room context.",
      {4, 9, 11});
  REQUIRE(scores.size() == 3);
  CHECK(scores[0].id == 4);
  CHECK(scores[0].relevance == Approx(0.92));
  CHECK(scores[0].description == "Red fabric armchair beside the window, matches the reference image.");
  CHECK(scores[1].id == 9);
  CHECK(scores[1].relevance == Approx(0.15));
  CHECK(scores[1].description == "grey office chair in the study");
  CHECK(scores[2].relevance == 0.0);
}

TEST_CASE("grounding replies that break the format are rejected", "[vlm][parse]") {
  CHECK_THROWS_WITH(parse_grounding_scores("4 0.9 red\n5 0.2 blue", {4, 9}),
                    "grounding reply: line 2: id 5 is not a candidate");
  CHECK_THROWS_WITH(parse_grounding_scores("4 1.2 very red", {4}),
                    "grounding reply: line 1 \"4 1.2 very red\": relevance 1.2 is outside [0, 1]");
  CHECK_THROWS_WITH(parse_grounding_scores("4 0.9 red", {4, 9}), "grounding reply: no line for candidate 9");
  CHECK_THROWS_WITH(parse_grounding_scores("", {4, 9}), "grounding reply: no line for candidates 4, 9");
  CHECK_THROWS_WITH(parse_grounding_scores("4 0.9 red\n4 0.8 red", {4, 9}),
                    "grounding reply: line 2: candidate 4 scored twice");
  CHECK_THROWS_WITH(parse_grounding_scores("4 0.9", {4}), Catch::Contains(": no description"));
  CHECK_THROWS_WITH(parse_grounding_scores("4 high red chair", {4}), Catch::Contains("no relevance number"));
  CHECK_THROWS_WITH(parse_grounding_scores("Here are my scores:\n4 0.9 red", {4}),
                    Catch::Contains("does not start with a candidate id"));
  CHECK_THROWS_AS(parse_grounding_scores("4 nan red", {4}), ParseError);
}

TEST_CASE("yes and no are read from the first line", "[vlm][parse]") {
  CHECK(parse_yes_no("Yes"));
  CHECK(parse_yes_no("  yes.\nThe sofa fills the last two observations."));
  CHECK(parse_yes_no("**YES**, the target is in view"));
  CHECK_FALSE(parse_yes_no("No"));
  CHECK_FALSE(parse_yes_no("no - the chair in view is blue, not red"));
  CHECK_FALSE(parse_yes_no("\n\nNo.\n"));
  CHECK_THROWS_WITH(parse_yes_no("Not sure"), "yes/no reply: first line \"Not sure\" does not start with Yes or No");
  CHECK_THROWS_AS(parse_yes_no("Yesterday"), ParseError);
  CHECK_THROWS_AS(parse_yes_no("The answer is yes"), ParseError);
  CHECK_THROWS_AS(parse_yes_no(""), ParseError);
  CHECK_THROWS_AS(parse_yes_no("Y"), ParseError);
}

TEST_CASE("ranked id lists keep the order and stop at trailing text", "[vlm][parse]") {
  CHECK(parse_ranked_ids("12\n3\n40", {3, 12, 40, 41}) == std::vector<int>{12, 3, 40});
  CHECK(parse_ranked_ids("- 12\n- Object 3: armchair, living room\n40.\n\nThese are near the sofa.",
                         {3, 12, 40}) == std::vector<int>{12, 3, 40});
  CHECK(parse_ranked_ids("7:sofa\n", {7}) == std::vector<int>{7});
}

TEST_CASE("ranked id lists with unknown ids, repeats or garbage are rejected", "[vlm][parse]") {
  CHECK_THROWS_WITH(parse_ranked_ids("12\n99", {3, 12}), "ranked-id reply: line 2: id 99 was not in the input graph");
  CHECK_THROWS_WITH(parse_ranked_ids("12\n12", {12}), "ranked-id reply: line 2: id 12 listed twice");
  CHECK_THROWS_WITH(parse_ranked_ids("3, 12", {3, 12}),
                    "ranked-id reply: line 1 \"3, 12\" is not an object id");
  CHECK_THROWS_AS(parse_ranked_ids("1. 12\n2. 3", {1, 2, 3, 12}), ParseError);
  CHECK_THROWS_AS(parse_ranked_ids("The most helpful objects are:\n12", {12}), ParseError);
  CHECK_THROWS_AS(parse_ranked_ids("", {12}), ParseError);
}
