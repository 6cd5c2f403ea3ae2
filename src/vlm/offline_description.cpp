// Reading a goal description into facts: its colour, room, support and the
// spatial relations it states. Written for English descriptions as GOAT-Bench
// has them (free sentences an LLM wrote: "nightstand with a teddy bear on
// it. the nightstand is located to the right of the table lamp and below the
// bed.") and as our generator writes them ("the red chair in the bedroom, on
// the rug, next to the bed"); the vocabulary is English's, not either
// writer's (tests/vlm/description_facts_test.cpp reads both).
#include <algorithm>
#include <cctype>

#include "stegnav/vlm/description_facts.hpp"

#include "offline_text.hpp"
#include "reply_text.hpp"

namespace stegnav::vlm {

using offline::drop_article;
using offline::is_word_char;
using offline::normal_category;

namespace {

struct Phrase {
  const char* words;
  RelationKind kind;
  bool takes_object;  // false: "to the left" alone says where, not of what
};

// Longest first where one phrase starts another.
const Phrase kRelationPhrases[] = {
    {"on the left side of", RelationKind::left_of, true},
    {"on the right side of", RelationKind::right_of, true},
    {"on the left of", RelationKind::left_of, true},
    {"on the right of", RelationKind::right_of, true},
    {"to the left of", RelationKind::left_of, true},
    {"to the right of", RelationKind::right_of, true},
    {"left of", RelationKind::left_of, true},
    {"right of", RelationKind::right_of, true},
    {"in front of", RelationKind::in_front_of, true},
    {"in the middle of", RelationKind::in, true},
    {"in the corner of", RelationKind::in, true},
    {"on top of", RelationKind::on, true},
    {"next to", RelationKind::next_to, true},
    {"adjacent to", RelationKind::next_to, true},
    {"close to", RelationKind::next_to, true},
    {"beside", RelationKind::next_to, true},
    {"besides", RelationKind::next_to, true},
    {"near", RelationKind::next_to, true},
    {"by", RelationKind::next_to, true},
    {"between", RelationKind::between, true},
    {"above", RelationKind::above, true},
    {"over", RelationKind::above, true},
    {"below", RelationKind::below, true},
    {"under", RelationKind::below, true},
    {"underneath", RelationKind::below, true},
    {"beneath", RelationKind::below, true},
    {"behind", RelationKind::behind, true},
    {"inside", RelationKind::in, true},
    {"on", RelationKind::on, true},
    {"in", RelationKind::in, true},
    {"at", RelationKind::in, true},
};

// Room words and the room type they name (the agent's room labels).
const std::pair<const char*, const char*> kRoomWords[] = {
    {"living room", "living room"}, {"family room", "living room"}, {"lounge", "living room"},
    {"dining room", "dining room"}, {"laundry room", "laundry room"}, {"laundry", "laundry room"},
    {"bedroom", "bedroom"},         {"guest room", "bedroom"},       {"nursery", "bedroom"},
    {"bathroom", "bathroom"},       {"restroom", "bathroom"},        {"washroom", "bathroom"},
    {"toilet room", "bathroom"},    {"kitchen", "kitchen"},          {"office", "office"},
    {"study", "office"},            {"hallway", "hallway"},          {"hall", "hallway"},
    {"corridor", "hallway"},        {"entryway", "hallway"},         {"foyer", "hallway"},
    {"closet", "closet"},           {"garage", "garage"},            {"basement", "basement"},
    {"attic", "attic"},             {"pantry", "pantry"},            {"balcony", "balcony"},
    {"porch", "porch"},             {"gym", "gym"},                  {"library", "library"},
};

// Words after which a room word still names the room ("the kitchen area",
// "the hallway with a picture"), not a thing of it ("the kitchen cabinet").
bool room_word_ends_phrase(const std::string& next) {
  static const char* const kFollowers[] = {"",     "area",  "with",  "and",   "is",    "where", "near",
                                           "next", "to",    "on",    "in",    "of",    "that",  "which",
                                           "there", "it",   "floor", "wall",  "corner", "side", "space",
                                           "for",  "by",    "close", "beside", "at",   "has",   "the"};
  return std::find(std::begin(kFollowers), std::end(kFollowers), next) != std::end(kFollowers);
}

// Words that end an object phrase ("the bed in the room", "the lamp with ...").
bool ends_object(const std::string& word) {
  static const char* const kStops[] = {"with",  "which", "that",   "where", "while",   "is",     "are",
                                       "was",   "it",    "located", "situated", "placed", "positioned",
                                       "and",   "or",    "then",   "look",  "find",    "towards", "toward",
                                       "facing", "made", "has",    "have",  "can",     "in",     "on",
                                       "at",    "of",    "from",   "to",    "for",     "near",   "next",
                                       "by",    "beside", "above", "below", "under",   "behind", "between",
                                       "inside", "close", "left",  "right", "over"};
  return std::find(std::begin(kStops), std::end(kStops), word) != std::end(kStops);
}

// Determiners and the like dropped from the front of an object phrase.
bool determiner(const std::string& word) {
  static const char* const kWords[] = {"the", "a",    "an",   "another", "its",  "their", "his",   "her",
                                       "some", "two", "three", "several", "other", "this", "that", "these",
                                       "those", "each", "one", "both",    "small", "large", "big"};
  return std::find(std::begin(kWords), std::end(kWords), word) != std::end(kWords);
}

bool pronoun(const std::string& word) { return word == "it" || word == "them" || word == "this" || word == "itself"; }

bool not_an_object_word(const std::string& phrase);

// Things that are not objects of the scene graph ("the wall", "an empty room").
bool not_an_object(const std::string& phrase) {
  const size_t space = phrase.rfind(' ');
  return not_an_object_word(phrase) || (space != std::string::npos && not_an_object_word(phrase.substr(space + 1)));
}

bool not_an_object_word(const std::string& phrase) {
  static const char* const kWords[] = {"wall",   "floor", "ceiling", "room", "view",    "image", "picture frame",
                                       "corner", "side",  "middle",  "top",  "bottom",  "area",  "left",
                                       "right",  "center", "centre", "front", "back",   "way",   "house",
                                       "end",    "edge",  "entrance"};
  return std::find(std::begin(kWords), std::end(kWords), phrase) != std::end(kWords);
}

struct Token {
  std::string word;  // lower case, or "," / "." for punctuation
  size_t begin = 0;
};

std::vector<Token> tokens_of(const std::string& text) {
  std::vector<Token> tokens;
  for (size_t i = 0; i < text.size();) {
    if (is_word_char(text[i]) || text[i] == '-' || text[i] == '\'') {
      size_t end = i;
      while (end < text.size() && (is_word_char(text[end]) || text[end] == '-' || text[end] == '\'')) ++end;
      tokens.push_back({text.substr(i, end - i), i});
      i = end;
    } else {
      if (text[i] == ',' || text[i] == ';' || text[i] == ':') tokens.push_back({",", i});
      if (text[i] == '.' || text[i] == '!' || text[i] == '?') tokens.push_back({".", i});
      ++i;
    }
  }
  return tokens;
}

// Length in tokens of `phrase` when it is said at tokens[at], else 0.
size_t phrase_at(const std::vector<Token>& tokens, size_t at, const char* phrase) {
  const std::vector<Token> words = tokens_of(phrase);
  if (at + words.size() > tokens.size()) return 0;
  for (size_t k = 0; k < words.size(); ++k) {
    if (tokens[at + k].word != words[k].word) return 0;
  }
  return words.size();
}

// A room word at tokens[at] that names a room (not "kitchen cabinet"): its
// room type and length in tokens.
std::pair<std::string, size_t> room_at(const std::vector<Token>& tokens, size_t at) {
  for (const auto& [words, room] : kRoomWords) {
    const size_t n = phrase_at(tokens, at, words);
    if (n == 0) continue;
    const std::string next = at + n < tokens.size() ? tokens[at + n].word : "";
    if (next == "," || next == "." || room_word_ends_phrase(next)) return {room, n};
  }
  return {"", 0};
}

// The object phrases from tokens[from]: "the bath sink and hand soap" ->
// {bath_sink, hand_soap}; stops at punctuation, a verb or relation word (an
// "and" joins phrases while the next word starts one). *end is the token
// after the last phrase.
std::vector<std::string> objects_from(const std::vector<Token>& tokens, size_t from, size_t* end) {
  std::vector<std::string> objects;
  std::vector<std::string> words;
  size_t i = from;
  const auto flush = [&] {
    // three words at most: the head noun and what qualifies it
    if (words.size() > 3) words.erase(words.begin(), words.end() - 3);
    while (!words.empty() && determiner(words.front())) words.erase(words.begin());
    std::string phrase;
    for (const std::string& w : words) phrase += (phrase.empty() ? "" : " ") + w;
    if (!phrase.empty()) objects.push_back(phrase);
    words.clear();
  };
  for (; i < tokens.size(); ++i) {
    const std::string& w = tokens[i].word;
    if (w == "," || w == ".") break;
    if (w == "and" && !words.empty()) {
      // "the bed and the lamp": another object; "and below the bed": a new relation
      const std::string next = i + 1 < tokens.size() ? tokens[i + 1].word : "";
      if (next == "," || next == "." || (ends_object(next) && !determiner(next))) break;
      flush();
      continue;
    }
    if (pronoun(w) && words.empty()) {
      words.push_back(w);
      ++i;
      break;
    }
    if (ends_object(w) && !(words.empty() && determiner(w))) break;
    words.push_back(w);
  }
  flush();
  *end = i;
  return objects;
}

bool linking_verb(const std::string& w) {
  return w == "is" || w == "are" || w == "was" || w == "located" || w == "situated" || w == "placed" ||
         w == "positioned" || w == "sits" || w == "stands" || w == "hangs" || w == "hanging";
}

// The noun phrase just before tokens[at], past a linking verb ("with a
// curtain above it": curtain; "the pillow is on the left side of": pillow).
std::string subject_before(const std::vector<Token>& tokens, size_t at) {
  std::vector<std::string> words;
  while (at > 0 && linking_verb(tokens[at - 1].word)) --at;
  for (size_t i = at; i-- > 0;) {
    const std::string& w = tokens[i].word;
    if (w == "," || w == "." || determiner(w) || ends_object(w)) break;
    words.insert(words.begin(), w);
    if (words.size() == 3) break;
  }
  std::string phrase;
  for (const std::string& w : words) phrase += (phrase.empty() ? "" : " ") + w;
  return phrase;
}

RelationKind inverse(RelationKind kind) {
  switch (kind) {
    case RelationKind::left_of: return RelationKind::right_of;
    case RelationKind::right_of: return RelationKind::left_of;
    case RelationKind::above: return RelationKind::below;
    case RelationKind::below: return RelationKind::above;
    case RelationKind::on: return RelationKind::below;  // "a teddy bear on it": the target is under it
    case RelationKind::in_front_of: return RelationKind::behind;
    case RelationKind::behind: return RelationKind::in_front_of;
    default: return kind;
  }
}

}  // namespace

const char* to_string(RelationKind kind) {
  switch (kind) {
    case RelationKind::on: return "on";
    case RelationKind::in: return "in";
    case RelationKind::next_to: return "next to";
    case RelationKind::left_of: return "left of";
    case RelationKind::right_of: return "right of";
    case RelationKind::above: return "above";
    case RelationKind::below: return "below";
    case RelationKind::in_front_of: return "in front of";
    case RelationKind::behind: return "behind";
    case RelationKind::between: return "between";
  }
  return "next to";
}

DescriptionFacts read_description(std::string_view text_in, const std::set<std::string>& colours,
                                  const std::string& target) {
  const std::string target_spelling = normal_category(target);
  DescriptionFacts facts;
  const std::vector<Token> tokens = tokens_of(detail::lower(text_in));
  bool head = true;  // before the first relation, comma or clause: the target's own words
  for (size_t i = 0; i < tokens.size();) {
    const std::string& w = tokens[i].word;
    if (w == "," || w == "." || w == "with" || w == "which" || w == "that" || w == "located" || w == "is") head = false;
    if (head && facts.colour.empty() && colours.count(w) > 0) facts.colour = w;
    // a room word naming a room, wherever it stands ("in the kitchen", "the bathroom area")
    if (const auto [room, n] = room_at(tokens, i); n > 0) {
      if (facts.room.empty()) facts.room = room;
      i += n;
      continue;
    }
    const Phrase* phrase = nullptr;
    size_t length = 0;
    for (const Phrase& p : kRelationPhrases) {
      if ((length = phrase_at(tokens, i, p.words)) > 0) {
        phrase = &p;
        break;
      }
    }
    if (phrase == nullptr) {
      ++i;
      continue;
    }
    head = false;
    size_t end = i + length;
    std::vector<std::string> objects = objects_from(tokens, i + length, &end);
    RelationKind kind = phrase->kind;
    // "with a curtain above it", "the pillow is on the left side of the
    // nightstand" (the target): the other thing is the subject, the relation seen from the target
    const bool to_target = objects.size() == 1 && (pronoun(objects.front()) ||
                                                   (!target_spelling.empty() && normal_category(objects.front()) == target_spelling));
    if (to_target) {
      const std::string subject = subject_before(tokens, i);
      objects.clear();
      if (!subject.empty() && normal_category(subject) != target_spelling) {
        objects.push_back(subject);
        kind = inverse(kind);
      }
    }
    DescriptionRelation relation;
    relation.kind = kind;
    for (const std::string& object : objects) {
      // a room named as the place ("on the left side of the hallway")
      const std::vector<Token> object_tokens = tokens_of(object);
      if (const auto [room, n] = room_at(object_tokens, 0); n == object_tokens.size() && n > 0) {
        if (facts.room.empty()) facts.room = room;
        continue;
      }
      if (not_an_object(object)) continue;
      relation.objects.push_back(normal_category(object));
    }
    if (!relation.objects.empty()) {
      const bool supports = kind == RelationKind::on || (kind == RelationKind::in && phrase->words == std::string("in"));
      if (supports && facts.support.empty()) {
        facts.support = relation.objects.front();
      }
      for (const std::string& object : relation.objects) {
        if (supports && object == facts.support) continue;
        if (std::find(facts.next_to.begin(), facts.next_to.end(), object) == facts.next_to.end()) {
          facts.next_to.push_back(object);
        }
      }
      facts.relations.push_back(std::move(relation));
    }
    i = std::max(end, i + length);
  }
  return facts;
}

}  // namespace stegnav::vlm
