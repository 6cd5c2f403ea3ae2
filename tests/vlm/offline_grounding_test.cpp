#include <catch2/catch.hpp>

#include "offline_prompts.hpp"
#include "stegnav/vlm/output_parsers.hpp"

using namespace stegnav;
using namespace stegnav::vlm;
using namespace stegnav::vlm::offline_test;

namespace {

double relevance_of(const std::vector<GroundingScore>& scores, int id) {
  for (const GroundingScore& s : scores) {
    if (s.id == id) return s.relevance;
  }
  FAIL("no score for " << id);
  return -1.0;
}

}  // namespace

TEST_CASE("grounding ranks the view equal to the reference image first", "[vlm][offline]") {
  Fill fill;
  fill.fields["<CLASS>"] = "chair";
  fill.fields["<QUERY_LINE>"] = "Reference image:";
  fill.images["<REFERENCE_IMAGE>"] = solid(64, kRed);
  fill.lists["<CANDIDATES>"] = {
      {"Instance 10: chair, room bedroom, position (1.20, -3.10, 0.45), near 7 bed", solid(64, kBlue)},
      {"Instance 11: chair, room kitchen, position (4.00, 1.00, 0.45), near 8 table", solid(64, kRed)},
      {"Instance 12: chair, room office, position (0.50, 2.00, 0.45), near 9 desk", solid(64, kGreen)}};
  OfflineReasoner reasoner(test_config());
  const auto scores =
      parse_grounding_scores(reasoner.complete(fill_prompt("grounding", PromptKind::instance_grounding, fill)).text,
                             {10, 11, 12});
  REQUIRE(scores.size() == 3);
  CHECK(scores[0].id == 10);  // in the given order
  CHECK(relevance_of(scores, 11) > 0.9);
  CHECK(relevance_of(scores, 10) < 0.5);
  CHECK(relevance_of(scores, 12) < 0.5);
  CHECK(scores[1].description.find("resembles") != std::string::npos);
}

TEST_CASE("grounding matches a description's colour, room and neighbours", "[vlm][offline]") {
  Fill fill;
  fill.fields["<CLASS>"] = "chair";
  fill.fields["<QUERY_LINE>"] = "Language query: the red chair in the bedroom, next to the bed";
  fill.lists["<CANDIDATES>"] = {
      {"Instance 20: chair, room bedroom, position (1.20, -3.10, 0.45), near 7 bed, 15 nightstand",
       square_image(64, kWhite, kRed)},
      {"Instance 21: chair, room bedroom, position (1.80, -3.00, 0.45), near 7 bed", square_image(64, kWhite, kBlue)},
      {"Instance 22: chair, room kitchen, position (4.00, 1.00, 0.45), near 8 table", square_image(64, kWhite, kRed)}};
  OfflineReasoner reasoner(test_config());
  const auto scores =
      parse_grounding_scores(reasoner.complete(fill_prompt("grounding", PromptKind::instance_grounding, fill)).text,
                             {20, 21, 22});
  CHECK(relevance_of(scores, 20) > 0.9);
  CHECK(relevance_of(scores, 20) > relevance_of(scores, 21) + 0.2);
  CHECK(relevance_of(scores, 20) > relevance_of(scores, 22) + 0.2);
  CHECK(scores[0].description.find("looks red") != std::string::npos);
  CHECK(scores[1].description.find("not red") != std::string::npos);
  CHECK(scores[2].description.find("not the bedroom") != std::string::npos);
}
