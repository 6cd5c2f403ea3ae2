#pragma once
// Strict readers of the five prompts' output formats (paper appendix "Core
// Prompt Templates"). Each takes the reply text and the ids that were in the
// prompt, and throws ParseError for anything else: an id that was not in the
// input, a malformed line, a relevance outside [0, 1].
//
// Tolerated everywhere: letter case, white space (leading, trailing, repeated,
// blank lines, CR LF), markdown decoration around an answer (a list bullet
// "- ", wrapping '*', '_', '`', '"', one trailing '.'), and trailing reasoning
// after the answer. Not tolerated: text before the answer.
//
// Ids are the prompt's own integer labels (non-negative, at most 9 digits);
// the agent maps them back to its strong ids.
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "stegnav/core/error.hpp"

namespace stegnav::vlm {

// A reply that does not follow its format; the message says why.
class ParseError : public Error {
 public:
  using Error::Error;
};

// Prompt 3. The first non-empty line is "Object <ID>", "Frontier <ID>" or
// "Image <ID>, <CLASS>"; later lines are reasoning and ignored.
struct NavigationChoice {
  enum class Target { object, frontier, image };
  Target target = Target::object;
  int id = -1;           // an id from the matching set of NavigationIds
  std::string category;  // Target::image only: <CLASS> as written (trimmed, non-empty)
};
struct NavigationIds {
  std::set<int> objects;    // object nodes in the serialised event graph
  std::set<int> frontiers;  // frontier nodes
  std::set<int> images;     // earlier images in the ordered image list
};
NavigationChoice parse_navigation_choice(std::string_view reply, const NavigationIds& valid);

// Prompt 2. One line "<id> <relevance> <description>" per candidate, every
// candidate exactly once, in any order; an optional "Instance" before the id
// and a ':' or ',' after the id or the relevance are accepted. Lines after
// the last candidate's are ignored. The description must not be empty and is
// kept as written (only a list bullet before the line is dropped).
struct GroundingScore {
  int id = -1;
  double relevance = 0.0;  // in [0, 1]
  std::string description;
};
std::vector<GroundingScore> parse_grounding_scores(std::string_view reply,
                                                   const std::set<int>& candidate_ids);

// Prompts 4 and 5. The first word of the first non-empty line is "Yes" or
// "No" (followed by nothing or by punctuation and reasoning).
bool parse_yes_no(std::string_view reply);

// Prompt 1. One id per line, ranked, at least one; a line may carry an
// optional "Object" before the id, and a ':' with an echoed description
// after it. The list ends at the first line that is not an id line; the
// first line must be one. Duplicates are an error.
std::vector<int> parse_ranked_ids(std::string_view reply, const std::set<int>& valid_ids);

}  // namespace stegnav::vlm
