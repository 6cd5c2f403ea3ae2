#include <catch2/catch.hpp>

#include <algorithm>

#include "offline_prompts.hpp"
#include "stegnav/vlm/output_parsers.hpp"

using namespace stegnav;
using namespace stegnav::vlm;
using namespace stegnav::vlm::offline_test;

namespace {

VlmRequest prefilter(const std::string& target, const std::string& graph, int max_selected) {
  Fill fill;
  fill.fields["<QUESTION>"] = "Can you find the " + target + "?";
  fill.fields["<SCENE_GRAPH>"] = graph;
  fill.fields["<MAX_SELECTED>"] = std::to_string(max_selected);
  return fill_prompt("prefilter", PromptKind::category_prefilter, fill);
}

const std::set<int> kPrefilterIds = {1, 2, 3, 4, 5, 6, 7, 8};
const char* kGraph =
    "1: bed, bedroom, [2]\n2: nightstand, bedroom, [1]\n3: chair, living room, [4]\n4: sofa, living room, [3]\n"
    "5: stool, kitchen, []\n6: chair, dining room, [7]\n7: dining_table, dining room, [6]\n8: toilet, bathroom, []";

}  // namespace

TEST_CASE("prefilter puts the target category first and keeps to the limit", "[vlm][offline]") {
  OfflineReasoner reasoner(test_config());
  const std::vector<int> ids = parse_ranked_ids(reasoner.complete(prefilter("chair", kGraph, 3)).text, kPrefilterIds);
  REQUIRE(ids.size() == 3);
  CHECK(std::set<int>(ids.begin(), ids.begin() + 2) == std::set<int>{3, 6});
  // then the look-alike stool or the co-occurring dining table
  CHECK((ids[2] == 5 || ids[2] == 7));
}

TEST_CASE("prefilter lists related nodes and leaves out unrelated ones", "[vlm][offline]") {
  OfflineReasoner reasoner(test_config());
  const std::vector<int> ids = parse_ranked_ids(reasoner.complete(prefilter("chair", kGraph, 20)).text, kPrefilterIds);
  const std::set<int> listed(ids.begin(), ids.end());
  CHECK(listed.count(5) == 1);  // stool looks like a chair
  CHECK(listed.count(7) == 1);  // chairs go with a dining table
  CHECK(listed.count(8) == 0);  // a toilet says nothing about chairs
  CHECK(ids.size() <= kPrefilterIds.size());
}

TEST_CASE("prefilter spreads its picks over the scene graph", "[vlm][offline]") {
  // three mutually neighbouring tables and one desk elsewhere: the second pick is the desk
  OfflineReasoner reasoner(test_config());
  const char* graph =
      "1: table, dining room, [2, 3]\n2: table, dining room, [1, 3]\n3: table, dining room, [1, 2]\n"
      "4: desk, office, []";
  const std::vector<int> ids = parse_ranked_ids(reasoner.complete(prefilter("chair", graph, 2)).text, {1, 2, 3, 4});
  REQUIRE(ids.size() == 2);
  CHECK(ids[0] != 4);
  CHECK(ids[1] == 4);
}

TEST_CASE("prefilter near-ties are broken by the seed", "[vlm][offline]") {
  const char* graph = "10: chair, bedroom, []\n11: chair, bedroom, []";
  std::set<int> firsts;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    OfflineReasoner reasoner(test_config(seed));
    const std::vector<int> ids = parse_ranked_ids(reasoner.complete(prefilter("chair", graph, 1)).text, {10, 11});
    REQUIRE(ids.size() == 1);
    firsts.insert(ids[0]);
  }
  CHECK(firsts == std::set<int>{10, 11});
}
