// Readers of the one-line answers: prompt 3 (navigation) and prompts 4 and 5
// (yes / no).
#include <cctype>

#include "stegnav/vlm/output_parsers.hpp"
#include "reply_text.hpp"

namespace stegnav::vlm {
namespace {

using namespace detail;

// "1, 2, 3" (at most ten, then "...") for messages.
std::string list_ids(const std::set<int>& ids) {
  std::string text;
  int shown = 0;
  for (int id : ids) {
    if (shown == 10) return text + ", ...";
    text += (shown++ == 0 ? "" : ", ") + std::to_string(id);
  }
  return text.empty() ? "none" : text;
}

int checked_id(const std::string& token, const std::set<int>& valid, const char* what) {
  const std::optional<int> id = parse_id(token);
  if (!id) throw ParseError(cat("navigation reply: ", what, " id ", quote(token), " is not a number"));
  if (valid.count(*id) == 0) {
    throw ParseError(cat("navigation reply: ", what, " ", *id, " was not in the prompt (",
                         what, " ids: ", list_ids(valid), ")"));
  }
  return *id;
}

// "Image <ID>, <CLASS>": the rest after "Image".
NavigationChoice image_choice(const std::string& rest, const std::set<int>& valid) {
  const size_t comma = rest.find(',');
  if (comma == std::string::npos) {
    throw ParseError(cat("navigation reply: \"Image ", rest, "\" has no \", <CLASS>\""));
  }
  NavigationChoice choice;
  choice.target = NavigationChoice::Target::image;
  choice.id = checked_id(trim(rest.substr(0, comma)), valid, "image");
  choice.category = strip_decoration(rest.substr(comma + 1));
  if (choice.category.empty()) throw ParseError("navigation reply: image choice without a class");
  return choice;
}

}  // namespace

NavigationChoice parse_navigation_choice(std::string_view reply, const NavigationIds& valid) {
  const std::vector<std::string> lines = non_empty_lines(reply);
  if (lines.empty()) throw ParseError("navigation reply: empty");
  const std::string answer = strip_decoration(lines[0]);
  std::string rest;
  const std::string keyword = lower(first_word(answer, &rest));
  if (keyword == "image") return image_choice(rest, valid.images);

  NavigationChoice choice;
  if (keyword == "object") {
    choice.target = NavigationChoice::Target::object;
    choice.id = checked_id(rest, valid.objects, "object");
  } else if (keyword == "frontier") {
    choice.target = NavigationChoice::Target::frontier;
    choice.id = checked_id(rest, valid.frontiers, "frontier");
  } else {
    throw ParseError(cat("navigation reply: first line ", quote(lines[0]),
                         " is not \"Object <ID>\", \"Frontier <ID>\" or \"Image <ID>, <CLASS>\""));
  }
  return choice;
}

bool parse_yes_no(std::string_view reply) {
  const std::vector<std::string> lines = non_empty_lines(reply);
  if (lines.empty()) throw ParseError("yes/no reply: empty");
  const std::string answer = strip_decoration(lines[0]);
  // the leading letters, then a word boundary
  size_t end = 0;
  while (end < answer.size() && std::isalpha(static_cast<unsigned char>(answer[end]))) ++end;
  const bool boundary = end == answer.size() || !std::isalnum(static_cast<unsigned char>(answer[end]));
  const std::string word = lower(answer.substr(0, end));
  if (boundary && word == "yes") return true;
  if (boundary && word == "no") return false;
  throw ParseError(cat("yes/no reply: first line ", quote(lines[0]), " does not start with Yes or No"));
}

}  // namespace stegnav::vlm
