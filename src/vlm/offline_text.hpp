#pragma once
// Text helpers of the offline reasoner (private to src/vlm): field splitting
// of the serialised lines, category and room spelling, and the facts of a
// question or a description.
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>
#include <nlohmann/json.hpp>

#include "stegnav/vlm/description_facts.hpp"

namespace stegnav::vlm::offline {

// Lower case, trimmed, spaces as '_' (the dataset's spelling: kitchen_counter).
std::string normal_category(std::string_view text);
// Lower case, trimmed, '_' as a space (room_categories.json: "living room").
std::string normal_room(std::string_view text);
// True for a room we cannot compare: "", "unknown", "room <k>".
bool unknown_room(const std::string& normal);

// Splits at ',' outside (), [] and "" and trims the pieces.
std::vector<std::string> split_fields(std::string_view text);
// The rest of `text` after `prefix` (exact, at the start), trimmed.
std::optional<std::string> after(std::string_view text, std::string_view prefix);
// The leading integer of `text` ("12: chair" -> 12), the rest trimmed into *rest.
std::optional<int> leading_id(std::string_view text, std::string* rest);
// The first number in `text` ("path cost 3.40 m" after the key -> 3.40).
std::optional<double> first_number(std::string_view text);
// "(1.20, -3.10)" -> {1.20, -3.10}.
std::vector<double> numbers_in_parentheses(std::string_view text);
// "[12 chair, 7 bed]" -> {{12, "chair"}, {7, "bed"}}; "[7, 15]" -> ids with "".
std::vector<std::pair<int, std::string>> id_list(std::string_view text);

enum class Modality { object, description, image };

// What a question asks: "Can you find the chair?", "... exactly described
// as: \"...\"?", "... shown in the reference image?" (also "Find the chair.").
struct QuestionFacts {
  std::string category;     // normal_category spelling, "" when none is named
  Modality modality = Modality::object;
  std::string description;  // the quoted description (or the whole text), description queries
};
// `categories` helps when the question names its category only inside a description.
QuestionFacts read_question(std::string_view question, const std::set<std::string>& categories);

using vlm::DescriptionFacts;
using vlm::DescriptionRelation;
using vlm::RelationKind;
using vlm::names_category;
using vlm::read_description;

// True when two normal_category spellings name the same kind of thing: equal,
// or one is the other's head noun ("bath_sink" and "sink", "table_lamp" and
// "lamp"), as descriptions qualify what a detector's vocabulary names plainly.
bool same_thing(const std::string& a, const std::string& b);

// Word helpers the text readers share.
bool is_word_char(char c);
// The word starting at `pos` (letters, digits, '_').
std::string word_at(const std::string& text, size_t pos);
// `text` without a leading article ("the", "a", "an", "another").
std::string drop_article(std::string text);

// Two decimals, as the prompts write numbers.
std::string fixed2(double value);

}  // namespace stegnav::vlm::offline
