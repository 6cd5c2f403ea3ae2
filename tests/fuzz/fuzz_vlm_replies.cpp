// The four VLM reply parsers (vlm/output_parsers.hpp) on the same reply
// text, each with the ids a prompt would have listed. A reply that parses
// must satisfy what the agent relies on: ids from the prompt, every
// grounding candidate once with a relevance in [0, 1], no duplicate ranks.
#include <set>

#include "fuzz/fuzz_support.hpp"
#include "stegnav/vlm/output_parsers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace stegnav;
  const std::string reply = fuzz::input_text(data, size);
  const std::set<int> ids = {0, 1, 2, 3, 7, 12, 123456789};
  const vlm::NavigationIds navigation_ids{{0, 1, 2, 12}, {3, 7}, {0, 1}};

  try {
    const vlm::NavigationChoice choice = vlm::parse_navigation_choice(reply, navigation_ids);
    const std::set<int>& valid = choice.target == vlm::NavigationChoice::Target::object     ? navigation_ids.objects
                                 : choice.target == vlm::NavigationChoice::Target::frontier ? navigation_ids.frontiers
                                                                                            : navigation_ids.images;
    fuzz::fuzz_require(valid.count(choice.id) == 1, "the navigation id was in the prompt");
    fuzz::fuzz_require(choice.target != vlm::NavigationChoice::Target::image || !choice.category.empty(),
                       "an image choice names a class");
  } catch (const vlm::ParseError&) {
  }

  for (const std::set<int>& candidates : {std::set<int>{1}, std::set<int>{0, 2, 3}}) {
    try {
      const std::vector<vlm::GroundingScore> scores = vlm::parse_grounding_scores(reply, candidates);
      fuzz::fuzz_require(scores.size() == candidates.size(), "one grounding score per candidate");
      std::set<int> seen;
      for (const vlm::GroundingScore& score : scores) {
        fuzz::fuzz_require(candidates.count(score.id) == 1 && seen.insert(score.id).second,
                           "each candidate scored once");
        fuzz::fuzz_require(score.relevance >= 0.0 && score.relevance <= 1.0, "relevance in [0, 1]");
        fuzz::fuzz_require(!score.description.empty(), "a grounding line has a description");
      }
    } catch (const vlm::ParseError&) {
    }
  }

  try {
    vlm::parse_yes_no(reply);
  } catch (const vlm::ParseError&) {
  }

  try {
    const std::vector<int> ranked = vlm::parse_ranked_ids(reply, ids);
    fuzz::fuzz_require(!ranked.empty(), "a ranked list has at least one id");
    std::set<int> seen;
    for (int id : ranked) {
      fuzz::fuzz_require(ids.count(id) == 1 && seen.insert(id).second, "ranked ids valid and distinct");
    }
  } catch (const vlm::ParseError&) {
  }
  return 0;
}
