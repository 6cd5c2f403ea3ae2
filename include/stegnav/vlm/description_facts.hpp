#pragma once
// What a goal description says, read as the offline reasoner reads it: the
// target's colour and room, what it stands on or is in, and the spatial
// relations it states (left of, above, next to, ...) with the things they
// name. Reads GOAT-Bench's descriptions (free sentences an LLM wrote) and
// ours (one template); the vocabulary is English's, not either writer's.
// The agent never calls it: the reasoner does, on the prompt's text.
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace stegnav::vlm {

// A spatial relation a description states between its target and other
// things, as GOAT-Bench's (LLM-written) descriptions and ours word them.
enum class RelationKind { on, in, next_to, left_of, right_of, above, below, in_front_of, behind, between };
const char* to_string(RelationKind kind);  // "on", "next to", "left of", ...

struct DescriptionRelation {
  RelationKind kind = RelationKind::next_to;
  std::vector<std::string> objects;  // what the target relates to, lower case, words joined by '_'
  bool operator==(const DescriptionRelation& o) const { return kind == o.kind && objects == o.objects; }
};

// The facts of a description, from our template ("the red chair in the
// bedroom, on the rug, next to the bed and the lamp") or from GOAT-Bench's
// free sentences ("picture located to the right of the cabinet, with a
// curtain above it and a flower below it."); empty strings when absent.
struct DescriptionFacts {
  std::string colour;                // a word of the colour vocabulary, said of the target
  std::string room;                  // the room it is in, lower case (a room word of the text)
  std::string support;               // category it stands on or is in ("" for floor / wall)
  std::vector<std::string> next_to;  // every other thing a relation names, lower case, words joined by '_'
  std::vector<DescriptionRelation> relations;  // in the order the text states them
  bool empty() const { return colour.empty() && room.empty() && support.empty() && next_to.empty(); }
  bool operator==(const DescriptionFacts& o) const {
    return colour == o.colour && room == o.room && support == o.support && next_to == o.next_to &&
           relations == o.relations;
  }
};
// `colours` is the colour vocabulary (ReasonerPriors::colour_names());
// `target`, when given, the category described: a relation whose object is
// the target itself is read from the other side ("the pillow is left of the
// nightstand": the nightstand has a pillow on its right).
DescriptionFacts read_description(std::string_view text, const std::set<std::string>& colours,
                                  const std::string& target = "");
// True when `text` names `category` (with '_' or spaces, or a plural).
bool names_category(std::string_view text, const std::string& category);

}  // namespace stegnav::vlm
